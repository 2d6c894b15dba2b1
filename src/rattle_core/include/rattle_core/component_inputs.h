#pragma once
// A component's inputs from other components, with the input policy chosen once (ROS-free, header only):
// in paced runs each input takes effect on arrival; in deterministic mode at its stamp plus a lag, at the
// first navigation update due (LaggedInput), so the same update takes it on any machine at any load. The
// component's callbacks call Receive; its navigation update calls OnUpdate first. Whoever calls them holds
// the component's lock, so an input's apply runs under it either way. `apply(value, t)` gets the time the
// input takes effect: its own stamp on arrival, the update's in deterministic mode.

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "rattle_core/lagged_input.h"

namespace rattle {

class ComponentInputs {
  struct ChannelBase {
    virtual ~ChannelBase() = default;
    virtual void ApplyDue(double t) = 0;
    virtual std::uint64_t late() const = 0;
  };

 public:
  template <typename T>
  class Channel : public ChannelBase {
   public:
    Channel(bool deterministic, double lag, std::function<void(const T&, double)> apply)
        : deterministic_(deterministic), queue_(lag), apply_(std::move(apply)) {}
    // An input stamped `stamp` [s sim time] has arrived.
    void Receive(double stamp, T value) {
      if (deterministic_) {
        queue_.Push(stamp, std::move(value));
      } else {
        apply_(value, stamp);
      }
    }
    std::size_t pending() const { return queue_.size(); }

   private:
    void ApplyDue(double t) override {
      queue_.ApplyDue(t, [&](const T& value) { apply_(value, t); });
    }
    std::uint64_t late() const override { return queue_.late(); }
    bool deterministic_;
    LaggedInput<T> queue_;
    std::function<void(const T&, double)> apply_;
  };

  explicit ComponentInputs(bool deterministic = false) : deterministic_(deterministic) {}
  bool deterministic() const { return deterministic_; }

  // A channel whose inputs `apply` takes, `lag` after their stamps in deterministic mode (kNextUpdate for
  // one stamped with the update its sender answered). The channel lives as long as this.
  template <typename T>
  Channel<T>* Add(std::function<void(const T&, double t)> apply, double lag = kDeterministicInputLag) {
    auto channel = std::make_unique<Channel<T>>(deterministic_, lag, std::move(apply));
    Channel<T>* raw = channel.get();
    channels_.push_back(std::move(channel));
    return raw;
  }
  // The navigation update stamped `t`: every channel's inputs due, the channels in the order they were
  // added, each channel's oldest first. Nothing in paced runs (applied on arrival).
  void OnUpdate(double t) {
    if (!deterministic_) return;
    for (auto& c : channels_) c->ApplyDue(t);
  }
  // Inputs that arrived after the update they were due at, over every channel (the run then depends on
  // the machine's timing).
  std::uint64_t late() const {
    std::uint64_t n = 0;
    for (const auto& c : channels_) n += c->late();
    return n;
  }

 private:
  bool deterministic_;
  std::vector<std::unique_ptr<ChannelBase>> channels_;
};

}  // namespace rattle
