# The estimator's thrust-scale calibration (rattle_estimator/thrust_calibration.h), beside rattle/param_est.
# rattle/param_est's theta is relative to FSW's FAM thrust model (what the planners command in): theta / k,
# where k is what the PMCs blow over what the FAM's model says. While the robot is the one FSW is configured
# with, its known mass (mob/inertia's) gives k; at the first model change (a grasp) k is frozen.
Header header                 # stamp = time of the last measurement used; frame_id = body

uint8 OFF=0                   # not asked for (~thrust_calibration false): k = 1, theta relative to the FAM's model
uint8 WAITING=1               # asked for, no mob/inertia mass yet
uint8 CALIBRATING=2           # k = known_mass / rattle/param_est's mass
uint8 CALIBRATED=3            # k frozen at the first model change
uint8 UNCALIBRATED=4          # a model change came before a known mass: k = 1
uint8 phase

float64 known_mass            # the mass k is calibrated against [kg] (0 before one is heard)
float64 thrust_scale          # k
float64 thrust_scale_sigma    # its standard deviation
float64[4] theta              # the robot's parameters k theta_fam: mass [kg], Ixx, Iyy, Izz [kg m^2]
float64[16] covariance        # 4x4 covariance of theta, row-major
float64[4] sigma              # square roots of the covariance diagonal
