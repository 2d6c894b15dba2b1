# Robust tube of the translational tube MPC (paper section III-C): ancillary gain, invariant set Z,
# disturbance bound W and the model it was computed for.
Header header
float64 mass                 # mass estimate used [kg]
float64 sigma_mass           # its standard deviation [kg]
float64[18] K                # ancillary gain, 3 x 6 row-major, u = v + K (x - z), x = [r, v]
float64[6] w_max             # W box half-widths on [r (m), v (m/s)] per step (paper eq. 8)
float64[6] z_max             # Z box bounds (support function along +/- each axis) on [r, v]
float64[] z_H                # Z (the true error) as half-spaces: rows of H (m x 6, row-major) ...
float64[] z_h                # ... and offsets, Z within {e : H e <= h} (32 directions per axis at Z's support)
float64[3] u_tightened       # force_max less the feedback's bound: the applied force stays below it [N]
float64 epsilon              # Rakovic epsilon used
uint32 terms                 # number of terms s of the approximation
float64 compute_time         # wall-clock time to compute Z [s]
# With the navigation error (rattle_control/tube.h): Z above bounds the true error x - z_bar; the
# controller checks the measured error x_hat - z_bar against Z_meas.
float64[6] z_measured_max    # Z_meas box bounds on [r, v]
float64[3] u_nominal         # nominal force bound per axis the tube allows (the nominal MPC and local planner plan within it) [N]
float64 z_box_position       # position half-width of Z's per-axis part [m] (obstacle margin: sqrt(3) z_box + z_round)
float64 z_round_position     # ... and of its isotropic part (Gaussian terms, navigation bias and latency) [m]
float64 z_round_perceived    # ... that part relative to a perceived obstacle (the robot's navigation frame, where
                             # the slow bias cancels: the bias's increments and latency) [m]
float64 control_sigma        # standard deviation of the feedback K e_hat [N]
bool feasible                # the tube exists at this estimate (u_nominal > 0)
bool robustly_stable         # A + B(m) K stable at both ends of the mass's 95 % interval
# What Z's position bound z_max[0] is made of, each part alone [m] (rattle_control/tube.h): the bounded
# force error's invariant set, the mass term's at u_nominal, the white terms (force disturbance and
# navigation noise through the loop) and the navigation bias at the confidence level, the latency. The
# sets add; the two Gaussian parts add as variances.
float64 z_part_force_error
float64 z_part_mass
float64 z_part_white
float64 z_part_bias
float64 z_part_latency
