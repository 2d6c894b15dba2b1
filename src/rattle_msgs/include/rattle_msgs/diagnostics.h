#pragma once
// Helper shared by the RATTLE nodes for filling diagnostic_msgs (header-only, ROS side only).

#include <diagnostic_msgs/KeyValue.h>

#include <cstdio>
#include <string>

namespace rattle_msgs {

// A diagnostics key/value with the number printed to 9 significant digits.
inline diagnostic_msgs::KeyValue KeyValue(const std::string& key, double value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", value);
  kv.value = buf;
  return kv;
}

}  // namespace rattle_msgs
