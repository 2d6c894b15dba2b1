#pragma once
// What the global planner node does with a search's result, ROS-free and unit tested: publish the new plan,
// keep the current one, plan the escape again from a later state, hold while the tube shrinks, or fault;
// and, when no route has the tube's clearance, the largest clearance that has one (the passage's room).

#include <functional>

namespace rattle_planner {

enum class GlobalOutcome { kPublish, kKeep, kRetryEscape, kWaitForTube, kFault };

struct GlobalResultFacts {
  bool planned = false;             // a new plan, clear of the obstacles as they are now
  bool current_plan_clear = false;  // a plan is being flown, not the first, the search was not for new
                                    // obstacles, and it is still clear of every obstacle
  bool wait_for_tube = false;       // WaitForTube below
  bool escape_failed = false;       // the start was inside some obstacle's margin and no escape from it was found
};

class GlobalOutcomePolicy {
 public:
  // A new plan is published; else a failed replan keeps the current plan while it is clear (the policy that
  // triggered it retries after its interval); else a failed escape is planned again from a later state, up to
  // kEscapeRetries times in a row (the robot brakes meanwhile: each state is a new problem, further from the
  // obstacle or slower); else, when the tube can shrink to a clearance with a route, hold; else fault.
  GlobalOutcome Decide(const GlobalResultFacts& facts);
  int escape_failures() const { return escape_failures_; }  // in a row, the one just decided included

  static constexpr int kEscapeRetries = 5;
  // Each escape attempt from a state this much later [s sim time]: the robot brakes meanwhile, so each is a
  // new problem (attempts from consecutive navigation updates all fail within 0.1 s of a crew member
  // appearing beside the robot, where an escape exists a couple of seconds later).
  static constexpr double kEscapeRetryWait = 0.5;

 private:
  int escape_failures_ = 0;
};

// No route at `margin` (the tube's clearance): margins from `floor` (the clearance once the mass is known, if
// below `margin`) down to `none` (no tube) in quarter steps, the largest first, through `plans(margin, salt)`.
// flyable: the first margin with a route (-1: none); not_flyable: the smallest margin tried without one.
struct PassageRoom {
  double flyable = -1.0;
  double not_flyable = 0.0;
};
PassageRoom FindPassageRoom(double margin, double floor, double none,
                            const std::function<bool(double margin, unsigned int salt)>& plans);

// Hold for the tube: the clearance once the mass is known (`floor_margin`) fits the room found, and the wait
// since the first refusal (`refused_for`) is shorter than `tube_wait`.
inline bool WaitForTube(double floor_margin, double flyable, double refused_for, double tube_wait) {
  return flyable >= 0.0 && floor_margin <= flyable && refused_for < tube_wait;
}

}  // namespace rattle_planner
