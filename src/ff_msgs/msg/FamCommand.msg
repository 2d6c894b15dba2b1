# Force and torque command from the controller to the force allocation module (FAM).
# Wire-compatible with Astrobee's ff_msgs/FamCommand (same fields, same order, same MD5).

Header header                                     # stamp = command time; frame_id = body

geometry_msgs/Wrench wrench                       # commanded body-frame force [N] and torque [N m] about mob/inertia's centre of mass (FSW's FAM allocates about it, gnc/pmc/src/fam.cc UpdateCOM)

geometry_msgs/Vector3 accel                       # commanded linear acceleration [m/s^2], body frame
geometry_msgs/Vector3 alpha                       # commanded angular acceleration [rad/s^2], body frame

uint8 status                                      # controller status (Astrobee GNC status code)

geometry_msgs/Vector3 position_error              # reference minus estimated position [m], world frame
geometry_msgs/Vector3 position_error_integrated   # integrated position error [m s], world frame
geometry_msgs/Vector3 attitude_error              # attitude error vector (vector part of the error quaternion, x2) [rad]
geometry_msgs/Vector3 attitude_error_integrated   # integrated attitude error [rad s]
float32 attitude_error_mag                        # magnitude of the attitude error [rad]

uint8 control_mode                                # Astrobee control mode (0 idle, 1 stopping, 2 nominal, 3 stopped)
