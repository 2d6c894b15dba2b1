#pragma once
// rattle_msgs/Event (rattle/events): what a component did, for the coordinator and the record.

#include <rattle_msgs/Event.h>
#include <ros/time.h>

#include <cstdint>
#include <string>

namespace rattle {

inline rattle_msgs::Event MakeEvent(const ros::Time& stamp, const char* source, std::uint8_t event,
                                    const std::string& reason, std::uint32_t global_replans = 0) {
  rattle_msgs::Event ev;
  ev.header.stamp = stamp;
  ev.source = source;
  ev.event = event;
  ev.reason = reason;
  ev.global_replans = global_replans;
  return ev;
}

}  // namespace rattle
