# The tube MPC at one control tick (rattle/tube_state, every tick while RATTLE commands): the nominal
# state z_bar the tick used and the measured tube error x_hat - z_bar (world frame), and what the
# controller concluded. With the truth (loc/truth/*) the true error x - z_bar follows.
Header header
float64[3] nominal_position      # z_bar position [m]
float64[3] nominal_velocity      # z_bar velocity [m/s]
float64[3] error_position        # x_hat - z_bar [m]
float64[3] error_velocity        # [m/s]
bool inside                      # the measured error inside Z_meas
bool reinitialised               # the nominal was re-initialised at the state this tick (an excursion)
uint64 excursions                # exits from Z_meas so far
uint64 excursion_ticks           # ticks outside Z_meas so far
