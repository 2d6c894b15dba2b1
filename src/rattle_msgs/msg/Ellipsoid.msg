# An axis-aligned ellipsoidal obstacle in the world frame (paper section II-B).
string name                      # unique obstacle name (scenario `obstacles[].name`)
geometry_msgs/Point center       # centroid [m], world frame
geometry_msgs/Vector3 semi_axes  # semi-axis lengths along world x, y, z [m], all > 0
