# An axis-aligned ellipsoidal obstacle in the world frame (paper section II-B); a perceived one where the
# robot sees it.
string name                      # unique obstacle name (scenario `obstacles[].name`)
geometry_msgs/Point center       # centroid [m], world frame
geometry_msgs/Vector3 semi_axes  # semi-axis lengths along world x, y, z [m], all > 0
bool perceived                   # seen by the robot (centre in its navigation frame: the true one + gnc/ekf's
                                 # position bias), not known in the map (scenario `perceived`)
