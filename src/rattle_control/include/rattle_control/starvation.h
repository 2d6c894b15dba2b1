#pragma once
// When RATTLE's controller is starved (CONTROL_STARVED in its heartbeat, after which the bridge hands back):
// the state bad (stale or invalid) on every tick for kStarvedAfter in a row while commanding. A single late
// navigation update costs one zero-wrench tick, not the mission. ROS-free.

namespace rattle_control {

class StarvationMonitor {
 public:
  enum class Change { kNone, kRaise, kClear };

  // [s] of bad state in a row: after the 0.3 s that make a state stale, so blind coasting ends 0.4 s after the
  // last state (0.5 s here let a 2 s outage coast 3 cm into a wall at 0.04 m/s).
  static constexpr double kStarvedAfter = 0.1;

  // A commanding tick at `now` [s], its state bad or not.
  Change OnTick(bool bad_state, double now) {
    if (!bad_state) {
      bad_since_ = -1.0;
      return Reset();
    }
    if (bad_since_ < 0.0) bad_since_ = now;
    if (starved_ || now - bad_since_ < kStarvedAfter) return Change::kNone;
    starved_ = true;
    return Change::kRaise;
  }
  // No longer commanding (handed back to FSW): not starved any more.
  Change OnHandedBack() {
    bad_since_ = -1.0;
    return Reset();
  }
  bool starved() const { return starved_; }

 private:
  Change Reset() {
    const bool was = starved_;
    starved_ = false;
    return was ? Change::kClear : Change::kNone;
  }
  double bad_since_ = -1.0;  // the first tick of the current run of bad-state ticks (< 0: none)
  bool starved_ = false;
};

}  // namespace rattle_control
