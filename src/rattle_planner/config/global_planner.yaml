# Global planner overrides: none. The shipped, tuned values are the defaults of
# rattle_planner::GlobalPlannerSettings (global_planner_settings.h) and GlobalPlannerNodeSettings
# (node_settings.h); the scenario gives the bounds, goal, robot radius and prior mass. Every key of
# those structs can be set here (or as a private parameter) — put a deliberate override here, with
# a comment saying why. A key the planner does not know is a configuration error.
