# A time-stamped trajectory {x_k, u_k, t_k}: a global plan (translational, 6-D state) or a local plan
# (full 6-DOF, 13-D state).
Header header                  # stamp = plan start time t_0; frame_id = world

uint8 GLOBAL = 0
uint8 LOCAL = 1
uint8 kind                     # GLOBAL or LOCAL
uint32 plan_id                 # increments with every new plan of this kind

uint8 state_dim                # 6: [r(3) m, v(3) m/s]; 13: [r(3), v(3), q(4) x y z w (world <- body), omega(3) rad/s body]
float64[] times                # t_k - t_0 [s], strictly increasing, length n
float64[] states               # n x state_dim, row-major; r, v in the world frame
float64[] wrenches             # n x 6, row-major: [Fx Fy Fz (N), tau_x tau_y tau_z (N m)], body frame (global: world-frame force, zero torque)

float64[] fim_diag             # diagonal of the Fisher information of theta over the plan (local plans; empty otherwise)
float64[] gamma                # information weights Gamma used (local plans; empty otherwise)

float64 cost                   # objective value of the solved problem
float64 solve_time             # wall-clock compute time [s]
bool fallback                  # true when this is a fallback, not a fresh solution
string reason                  # why a fallback was used (empty otherwise)
bool brake                     # a braking fallback (nothing else usable): the controller brakes to rest at its
                               # own authority (rattle_control's Stop law) until a plan that is not one
