# Online estimate of the robot's centre of mass (beside rattle/param_est's theta): where it is, body frame,
# and how far FSW's belief (mob/inertia's com, the point FSW's FAM allocates torque about) is from it.
Header header                 # stamp = time of the last measurement used; frame_id = body

float64[3] com                # estimate [m], body frame
float64[3] com_believed       # FSW's centre of mass the estimate is relative to (mob/inertia) [m]
float64[9] covariance         # 3x3 covariance of com, row-major [m^2]
float64[3] sigma              # square roots of the covariance diagonal [m]
