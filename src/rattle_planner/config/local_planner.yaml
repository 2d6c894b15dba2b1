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
