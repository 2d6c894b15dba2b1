# Navigation filter output. Wire-compatible with Astrobee's ff_msgs/EkfState (same MD5).
# astrobee_sim_lite fills it from the true state plus configurable Gaussian noise.

Header header                  # stamp = measurement time; frame_id = world
string child_frame_id          # body frame name ("body")

geometry_msgs/Pose pose        # body pose in the world frame: position [m], orientation (world <- body)
geometry_msgs/Vector3 velocity # linear velocity of the body origin [m/s], WORLD frame (Astrobee convention)
geometry_msgs/Vector3 omega    # angular velocity [rad/s], body frame
geometry_msgs/Vector3 gyro_bias   # gyroscope bias estimate [rad/s], body frame
geometry_msgs/Vector3 accel       # linear acceleration [m/s^2], body frame, bias removed
geometry_msgs/Vector3 accel_bias  # accelerometer bias estimate [m/s^2], body frame

# Diagonal of the covariance, in this order: orientation (3) [rad^2], gyro bias (3),
# velocity (3) [m^2/s^2], accel bias (3), position (3) [m^2]
float32[15] cov_diag

uint8 confidence               # localisation confidence
uint8 CONFIDENCE_GOOD = 0
uint8 CONFIDENCE_POOR = 1
uint8 CONFIDENCE_LOST = 2

uint8 aug_state_enum           # augmented-state bookkeeping (unused by RATTLE)

uint8 status                   # filter status; STATUS_INVALID means the estimate must not be used
uint8 STATUS_INVALID = 255

uint8 of_count                 # optical-flow features used
uint8 ml_count                 # map landmarks used

geometry_msgs/Pose hr_global_pose   # handrail-relative pose (unused by RATTLE)

float32[50] ml_mahal_dists     # Mahalanobis distances of map landmarks (unused by RATTLE)

bool estimating_bias           # true while the filter is estimating IMU biases
