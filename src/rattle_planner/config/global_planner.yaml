# Global planner settings (design section 4, reference implementation's ISS values). The scenario
# supplies the bounds, goal, robot radius and prior mass; anything here overrides the defaults.
algorithm: rrt               # rrt (paper) or sst (OMPL's SST, for comparison)
primitive_force: 0.1         # default primitives: +-0.1 N on each world axis, and zero [N]
hold_time: 2.0               # each primitive held this long = waypoint spacing [s]
integration_step: 0.05       # propagation step [s]
max_iterations: 10000
time_limit: 1.0              # per plan, wall clock [s]
goal_bias: 0.05
goal_tolerance: 0.2          # goal region radius [m]
velocity_weight: 0.01        # tree distance |dp| + w |dv|
max_speed: 0.05              # [m/s]
collision_margin: 0.02       # clearance beyond contact demanded of every segment [m]
steer_best_primitive: true   # try all primitives, keep the one ending nearest the sample
mass_replan_threshold: 0.1   # relative mass-estimate change that triggers a replan
mass_replan_min_interval: 10.0  # [s] between mass-triggered replans
plan_on_start: true
publish_tree: true
max_tree_markers: 20000
