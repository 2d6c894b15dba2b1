# A point on a reference trajectory. Wire-compatible with Astrobee's ff_msgs/ControlState.

time when                     # time at which this state applies
geometry_msgs/Pose pose       # position [m] and attitude (world <- body), world frame
geometry_msgs/Twist twist     # linear [m/s] world frame, angular [rad/s] body frame
geometry_msgs/Twist accel     # linear [m/s^2] world frame, angular [rad/s^2] body frame
