#pragma once
// Publishing through a shared pointer without an allocation per message (library rattle_ros).
//
// roscpp hands a message published by reference (ros::Publisher::publish(const M&)) to every subscriber as
// bytes: it serialises the message, queues it for its poll thread (a pipe write to wake that thread), and
// each subscriber in the same process deserialises a copy of its own, one thread hand-off later. Published
// through a shared pointer, the message goes to the subscribers of the same process at once, from the
// publisher's thread, as that pointer; roscpp serialises it only for subscribers in other processes or
// ones that take bytes (a recorder's ShapeShifter). In a nodelet manager running at many times real time
// that hand-off was most of what a navigation update cost.
//
// SharedPublisher copies the message into one no subscriber holds any more, from a pool that grows only
// while subscribers hold every message of it (a subscriber's queue), so a steady stream allocates nothing.
// It is a drop-in for a ros::Publisher member: `pub_ = nh.advertise<M>(...)`, `pub_.publish(msg_)`.
#include <ros/ros.h>

#include <boost/make_shared.hpp>
#include <boost/shared_ptr.hpp>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace rattle {

template <class M>
class SharedPublisher {
 public:
  SharedPublisher() = default;
  SharedPublisher(const SharedPublisher&) = delete;
  SharedPublisher& operator=(const SharedPublisher&) = delete;
  // Takes over an advertised publisher (the pool is kept).
  SharedPublisher& operator=(const ros::Publisher& pub) {
    std::lock_guard<std::mutex> lock(mutex_);
    pub_ = pub;
    return *this;
  }

  // Publishes a copy of `msg`; subscribers may hold the copy after this returns, `msg` stays the caller's.
  // Thread-safe.
  void publish(const M& msg) const {
    boost::shared_ptr<M> out;
    ros::Publisher pub;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::size_t n = pool_.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = (next_ + i) % n;
        if (pool_[k].use_count() == 1) {  // only the pool holds it: no subscriber can reach it any more
          out = pool_[k];
          next_ = (k + 1) % n;
          break;
        }
      }
      if (!out) {
        pool_.push_back(boost::make_shared<M>());
        out = pool_.back();
        next_ = 0;
      }
      *out = msg;  // assignment keeps the slot's vector and string capacity
      pub = pub_;
    }
    pub.publish(out);
  }

  // As ros::Publisher's.
  std::uint32_t getNumSubscribers() const { return publisher().getNumSubscribers(); }
  std::string getTopic() const { return publisher().getTopic(); }
  // The messages the pool holds (tests: it stops growing once subscribers let go).
  std::size_t pool_size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pool_.size();
  }

 private:
  ros::Publisher publisher() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pub_;
  }

  mutable std::mutex mutex_;
  ros::Publisher pub_;
  mutable std::vector<boost::shared_ptr<M>> pool_;
  mutable std::size_t next_ = 0;
};

}  // namespace rattle
