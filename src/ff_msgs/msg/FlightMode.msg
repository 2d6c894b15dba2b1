# A flight mode on mob/flight_mode (latched, published by the choreographer).
# Field for field Astrobee's ff_msgs/FlightMode.

std_msgs/Header header            # metadata

string name                       # name of the flight mode (off, quiet, nominal, difficult, precision)

bool control_enabled              # is control enabled in this mode?

# Tolerances (SI units)
float32 tolerance_pos_endpoint    # endpoint position tolerance [m]
float32 tolerance_pos             # position tolerance [m]
float32 tolerance_vel             # velocity tolerance [m/s]
float32 tolerance_att             # attitude tolerance [rad]
float32 tolerance_omega           # angular rate tolerance [rad/s]
float32 tolerance_time            # acceptable lag between TX and RX of control [s]

# Controller gains
geometry_msgs/Vector3 att_kp      # attitude proportional gain
geometry_msgs/Vector3 att_ki      # attitude integral gain
geometry_msgs/Vector3 omega_kd    # attitude derivative gain
geometry_msgs/Vector3 pos_kp      # position proportional gain
geometry_msgs/Vector3 pos_ki      # position integral gain
geometry_msgs/Vector3 vel_kd      # position derivative gain

# Hard limits on planning
float32 hard_limit_vel            # [m/s]
float32 hard_limit_accel          # [m/s^2]
float32 hard_limit_omega          # [rad/s]
float32 hard_limit_alpha          # [rad/s^2]

# Impeller speed
uint8 speed                       # current speed gain
uint8 SPEED_MIN        = 0        # min acceptable gain
uint8 SPEED_OFF        = 0        # blowers off
uint8 SPEED_QUIET      = 1        # quiet mode
uint8 SPEED_NOMINAL    = 2        # nominal mode
uint8 SPEED_AGGRESSIVE = 3        # aggressive mode
uint8 SPEED_MAX        = 3        # max acceptable gain
