# Information weights from COVARWEIGHT (paper Fig. 4), per parameter (m, Ixx, Iyy, Izz).
Header header
float64[4] gamma        # weights in use (dimensionless cost scaling)
float64[4] gamma0       # initial weights Gamma_0
float64[4] sigma        # current standard deviations [kg, kg m^2]
float64[4] sigma_floor  # noise floors sigma_n [kg, kg m^2]
float64 alpha           # shut-off tolerance: gamma_i = 0 once sigma_i <= alpha * sigma_floor_i
float64 beta            # decay rate of the weights as sigma falls
bool[4] active          # gamma_i > 0
