#pragma once
// Helpers shared by the RATTLE nodes for filling diagnostic_msgs (header-only, ROS side only).

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_msgs/KeyValue.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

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

// The status of a node that could not start, naming the problem.
inline diagnostic_msgs::DiagnosticStatus ConfigErrorStatus(const std::string& name, const std::string& error) {
  diagnostic_msgs::DiagnosticStatus status;
  status.name = name;
  status.hardware_id = "rattle";
  status.level = diagnostic_msgs::DiagnosticStatus::ERROR;
  status.message = "configuration error: " + error;
  return status;
}

// The last N compute times [ms]; Add() never allocates (it runs on hot paths), the summaries do.
template <std::size_t N>
class TimingRing {
 public:
  void Add(double ms) { samples_[count_++ % N] = ms; }
  std::size_t size() const { return std::min(count_, N); }
  double P50() const {
    const std::vector<double> v = Sorted();
    return v.empty() ? 0.0 : v[v.size() / 2];
  }
  double Max() const { return size() ? *std::max_element(samples_.begin(), samples_.begin() + size()) : 0.0; }

 private:
  std::vector<double> Sorted() const {
    std::vector<double> v(samples_.begin(), samples_.begin() + size());
    std::sort(v.begin(), v.end());
    return v;
  }
  std::array<double, N> samples_{};
  std::size_t count_ = 0;
};

}  // namespace rattle_msgs
