# The estimator's prior and noise for a bag from the robot (`rattle replay BAG --robot FILE`), where there is
# no scenario: keys of the estimator's settings (rattle_estimator/settings.h). Mass and inertia are the
# paper's deliberately wrong prior (section IV); com_offset is where the FAM was told the centre of mass is
# (astrobee/config/worlds/iss.config world_inertia_com) -- the wrench's torque is about it.
prior_theta: [15.0, 0.1, 0.1, 0.1]           # [m kg, Ixx, Iyy, Izz kg m^2]
prior_sigma: [3.87, 0.0707, 0.0707, 0.0707]  # sqrt(diag P0)
com_offset: [0.003713818, -0.000326347, -0.002532192]
sigma_velocity: 0.0005                       # gnc/ekf velocity noise [m/s]
sigma_omega: 0.0005                          # gnc/ekf rate noise [rad/s]
