# Robust tube of the translational tube MPC (paper section III-C): ancillary gain, invariant set Z,
# disturbance bound W and the model it was computed for.
Header header
float64 mass                 # mass estimate used [kg]
float64 sigma_mass           # its standard deviation [kg]
float64[18] K                # ancillary gain, 3 x 6 row-major, u = v + K (x - z), x = [r, v]
float64[6] w_max             # W box half-widths on [r (m), v (m/s)] per step (paper eq. 8)
float64[6] z_max             # Z box bounds (support function along +/- each axis) on [r, v]
float64[] z_H                # Z in H-representation: rows of H (m x 6, row-major) ...
float64[] z_h                # ... and offsets, Z = {e : H e <= h}
float64[3] u_tightened       # tightened nominal force bound per axis [N]
float64 epsilon              # Rakovic epsilon used
uint32 terms                 # number of terms s of the approximation
float64 compute_time         # wall-clock time to compute Z [s]
