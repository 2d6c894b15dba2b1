# Local planner overrides: none. The shipped, tuned values are the defaults of
# rattle_planner::LocalPlannerSettings (local_planner_settings.h), LocalPlannerNodeSettings
# (node_settings.h) and rattle::InfoWeightSettings (Gamma_0, alpha, beta, sigma_floor); the
# scenario gives the robot, the noise and its `rattle:` block. Every key of those structs can be set
# here (or as a private parameter) — put a deliberate override here, with a comment saying why. A
# key the planner does not know is a configuration error.
