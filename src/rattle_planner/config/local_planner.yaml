# Local planner settings (design section 4). The scenario supplies the robot radius, noise, limits
# and COVARWEIGHT's gamma0 / alpha / beta / sigma_floor; anything here overrides the defaults.
horizon_nodes: 40        # N
dt: 0.3                  # node spacing [s]; N dt = 12 s
replan_period: 12.0      # T_l [s, sim time]
force_max: 0.15          # per world axis [N]
torque_max: 0.015        # per body axis [N m]
max_speed: 0.05          # [m/s]
terminal_speed: 0.01     # |v| at the end of each plan [m/s]
max_rate: 0.1745         # [rad/s]
q_pos: 10.0
q_vel: 5.0
q_att: 1.0
q_rate: 1.0
terminal_weight: 10.0
r_force: 1.0
r_torque: 1.0
obstacle_margin: 0.015   # beyond the robot radius [m]
max_iterations: 200      # Ipopt
time_limit: 1.0          # Ipopt CPU time per solve [s]
tolerance: 1.0e-4
# Independent measurements per second behind the plan's Fisher information. The sensitivity FIM
# counts every 62.5 Hz sample as independent and ignores the process disturbance the estimator
# must average out; on iss_default the estimator realised ~1 % of the information planned that
# way, so plans barely excited the inertias. At 1 Hz planned and realised information agree
# within a few times (measured: ~8e7 planned per 12 s plan, ~1e8 realised over a run).
measurement_rate: 1.0
# Plans start plan_lead ahead on the plan being flown (a node: a multiple of dt), so the solve runs
# while the robot flies on and the controller switches at t0 without a jump. It must cover the
# solve time in sim time: informative p95 ~0.6 s wall = 3 s of sim time at real_time_factor 5.
plan_lead: 3.0           # [s, sim time]
max_deviation: 0.05      # farther than this from the plan being flown: plan from the current state [m]
info_on_final_horizon: false  # Gamma = 0 on the horizon that ends at the goal (it settles there)
