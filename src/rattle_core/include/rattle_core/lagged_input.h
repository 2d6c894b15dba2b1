#pragma once
// Deterministic mode's rule for an input from another component (ROS-free, header only): it takes effect
// at the first navigation update stamped at least a lag after the input's own stamp, not when it happens
// to arrive. In deterministic mode every component answers each gnc/ekf before the
// simulator steps on, so whatever a component published while answering update t has reached every
// subscriber before update t + lag is handled: the input takes effect at the same update on any machine
// at any load. (On arrival it could land just before or just after the subscriber handled update t.)

#include <cstdint>
#include <deque>
#include <utility>

namespace rattle {

// [s] of sim time: well above the 16 ms between navigation updates plus the estimator's latency (its
// estimate stamped s is published once gnc/ekf stamped >= s and the wrench to s have arrived).
constexpr double kDeterministicInputLag = 0.1;
// For inputs stamped with the gnc/ekf stamp their sender was answering (the bridge's hand-over, the
// coordinator's status, the controller's tube): they take effect at the next update, the one after it.
constexpr double kNextUpdate = 1e-9;

template <typename T>
class LaggedInput {
 public:
  explicit LaggedInput(double lag = kDeterministicInputLag) : lag_(lag) {}
  // An input stamped `stamp` (sim time) has arrived. Late (counted) when it was due at an update already
  // handled: it then takes effect at the next one, and the run depends on the machine's timing.
  void Push(double stamp, T value) {
    if (stamp <= handled_ - lag_) ++late_;
    queue_.emplace_back(stamp, std::move(value));
  }
  // The inputs due at the navigation update stamped `now`, oldest first, each passed to `apply`
  // (inputs arrive in stamp order per publisher; a late one is applied with the next due).
  template <typename F>
  int ApplyDue(double now, F&& apply) {
    int n = 0;
    if (now > handled_) handled_ = now;
    while (!queue_.empty() && queue_.front().first <= now - lag_) {
      apply(queue_.front().second);
      queue_.pop_front();
      ++n;
    }
    return n;
  }
  bool empty() const { return queue_.empty(); }
  std::size_t size() const { return queue_.size(); }
  std::uint64_t late() const { return late_; }

 private:
  double lag_;
  double handled_ = -1e300;  // the latest update handled (ApplyDue's now)
  std::uint64_t late_ = 0;
  std::deque<std::pair<double, T>> queue_;
};

}  // namespace rattle
