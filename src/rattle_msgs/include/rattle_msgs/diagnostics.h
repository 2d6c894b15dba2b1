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

// Compute times [ms] of a periodic component: quantiles over the last N samples, and over the whole
// run the count, the maximum and the samples longer than the period (missed periods). Add() never
// allocates (it runs on hot paths); the summaries do.
template <std::size_t N>
class TimingRing {
 public:
  explicit TimingRing(double period_ms = 0.0) : period_ms_(period_ms) {}
  void set_period_ms(double period_ms) { period_ms_ = period_ms; }
  void Add(double ms) {
    samples_[count_++ % N] = ms;
    max_ = std::max(max_, ms);
    if (period_ms_ > 0.0 && ms > period_ms_) ++missed_;
  }
  std::size_t size() const { return std::min(count_, N); }
  std::size_t count() const { return count_; }
  std::size_t missed() const { return missed_; }
  double period_ms() const { return period_ms_; }
  double P50() const { return Quantile(0.50); }
  double P95() const { return Quantile(0.95); }
  double Max() const { return max_; }

  // The keys <prefix>_n, _p50, _p95, _max, _period, _missed appended to `values`.
  void AppendTo(const std::string& prefix, std::vector<diagnostic_msgs::KeyValue>* values) const {
    values->push_back(KeyValue(prefix + "_n", static_cast<double>(count_)));
    values->push_back(KeyValue(prefix + "_p50", P50()));
    values->push_back(KeyValue(prefix + "_p95", P95()));
    values->push_back(KeyValue(prefix + "_max", max_));
    values->push_back(KeyValue(prefix + "_period", period_ms_));
    values->push_back(KeyValue(prefix + "_missed", static_cast<double>(missed_)));
  }

 private:
  double Quantile(double q) const {
    std::vector<double> v(samples_.begin(), samples_.begin() + size());
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
  }
  std::array<double, N> samples_{};
  std::size_t count_ = 0;
  std::size_t missed_ = 0;
  double max_ = 0.0;
  double period_ms_;
};

}  // namespace rattle_msgs
