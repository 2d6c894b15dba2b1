# Online estimate of the inertial parameters theta = [m, Ixx, Iyy, Izz] (paper eq. 4).
Header header                 # stamp = time of the last measurement used; frame_id = body

float64[4] theta              # estimate: mass [kg], Ixx, Iyy, Izz [kg m^2] about the centre of mass, body axes
float64[16] covariance        # 4x4 covariance of theta, row-major, units of theta squared
float64[4] sigma              # square roots of the covariance diagonal, same units as theta

bool reset                    # true when the estimate was reset to the prior since the last message
uint32 reset_count            # resets since start-up (infeasible estimate)
bool model_change             # true when a sudden model change was detected since the last message
uint32 model_change_count     # detected model changes since start-up (covariance re-inflated)

uint32 measurements_used      # measurements processed since start-up
uint32 wrenches_used          # applied-wrench samples processed since start-up
uint32 rejected_count         # total rejected samples (sum of the four counters below)
uint32 rejected_nonfinite     # samples with NaN or Inf
uint32 rejected_duplicate     # samples with a stamp already seen
uint32 rejected_out_of_order  # samples older than the reorder buffer
uint32 rejected_stale         # samples too old relative to the newest input
