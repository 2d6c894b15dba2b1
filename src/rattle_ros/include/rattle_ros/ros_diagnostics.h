#pragma once
// Filling diagnostic_msgs the same way in every RATTLE node (library rattle_ros, header-only).

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_msgs/KeyValue.h>

#include <cstdio>
#include <string>
#include <vector>

#include "rattle_core/timing.h"

namespace rattle {

// A diagnostics key/value with the number printed to 9 significant digits.
inline diagnostic_msgs::KeyValue KeyValue(const std::string& key, double value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", value);
  kv.value = buf;
  return kv;
}

// A diagnostics key/value with a text value.
inline diagnostic_msgs::KeyValue KeyValue(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

// The status of a node that could not start, naming the problem.
inline diagnostic_msgs::DiagnosticStatus ConfigErrorStatus(const std::string& name, const std::string& error) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = name;
  status.hardware_id = "rattle";
  status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  status.message = "configuration error: " + error;
  return status;
}

// The keys <prefix>_n, _p50, _p95, _max, _period, _missed of `ring` appended to `values`.
template <std::size_t N>
void AppendTiming(const std::string& prefix, const TimingRing<N>& ring,
                  std::vector<diagnostic_msgs::KeyValue>* values) {
  values->push_back(KeyValue(prefix + "_n", static_cast<double>(ring.count())));
  values->push_back(KeyValue(prefix + "_p50", ring.P50()));
  values->push_back(KeyValue(prefix + "_p95", ring.P95()));
  values->push_back(KeyValue(prefix + "_max", ring.Max()));
  values->push_back(KeyValue(prefix + "_period", ring.period_ms()));
  values->push_back(KeyValue(prefix + "_missed", static_cast<double>(ring.missed())));
}

}  // namespace rattle
