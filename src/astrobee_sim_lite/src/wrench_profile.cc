#include "astrobee_sim_lite/wrench_profile.h"

#include <algorithm>
#include <utility>

namespace astrobee_sim_lite {

WrenchProfile::WrenchProfile(std::vector<WrenchSegment> segments) : segments_(std::move(segments)) {}

rattle::Input WrenchProfile::At(double t) const {
  rattle::Input sum = rattle::Input::Zero();
  for (const WrenchSegment& s : segments_) {
    if (t >= s.t_start && t < s.t_end) sum += s.wrench;
  }
  return sum;
}

double WrenchProfile::EndTime() const {
  double end = 0.0;
  for (const WrenchSegment& s : segments_) end = std::max(end, s.t_end);
  return end;
}

}  // namespace astrobee_sim_lite
