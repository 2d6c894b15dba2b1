#include "rattle_planner/global_outcome.h"

namespace rattle_planner {

GlobalOutcome GlobalOutcomePolicy::Decide(const GlobalResultFacts& f) {
  const bool retry_escape =
      !f.planned && !f.current_plan_clear && !f.wait_for_tube && f.escape_failed && escape_failures_ < kEscapeRetries;
  escape_failures_ = retry_escape ? escape_failures_ + 1 : 0;
  if (f.planned) return GlobalOutcome::kPublish;
  if (f.current_plan_clear) return GlobalOutcome::kKeep;
  if (retry_escape) return GlobalOutcome::kRetryEscape;
  if (f.wait_for_tube) return GlobalOutcome::kWaitForTube;
  return GlobalOutcome::kFault;
}

PassageRoom FindPassageRoom(double margin, double floor, double none,
                            const std::function<bool(double margin, unsigned int salt)>& plans) {
  PassageRoom room;
  room.not_flyable = margin;
  if (floor < margin - 1e-4 && plans(floor, 5u)) {
    room.flyable = floor;
    return room;
  }
  room.not_flyable = floor;
  for (int k = 3; k >= 0 && room.flyable < 0.0; --k) {
    const double m = none + (floor - none) * k / 4.0;
    if (plans(m, static_cast<unsigned int>(k + 1))) {
      room.flyable = m;
    } else {
      room.not_flyable = m;
    }
  }
  return room;
}

}  // namespace rattle_planner
