#pragma once
// Compute-time statistics shared by the nodes (diagnostics) and the benchmarks (bench.json), with
// one quantile rule: the nearest rank, index round(q (n - 1)) of the sorted samples.

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace rattle {

// The q-quantile (q in [0, 1]) of `sorted` (ascending); 0 for no samples.
inline double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(i, sorted.size() - 1)];
}

// Compute times [ms] of a periodic component: quantiles over the last N samples, and over the whole
// run the count, the maximum and the samples longer than the period (missed periods). Add() never
// allocates (it runs on hot paths); the quantiles do.
template <std::size_t N>
class TimingRing {
 public:
  explicit TimingRing(double period_ms = 0.0) : period_ms_(period_ms) {}
  void set_period_ms(double period_ms) { period_ms_ = period_ms; }
  // Records one sample [ms].
  void Add(double ms) {
    samples_[count_++ % N] = ms;
    max_ = std::max(max_, ms);
    if (period_ms_ > 0.0 && ms > period_ms_) ++missed_;
  }
  std::size_t size() const { return std::min(count_, N); }
  std::size_t count() const { return count_; }
  std::size_t missed() const { return missed_; }
  double period_ms() const { return period_ms_; }
  double P50() const { return RecentQuantile(0.50); }
  double P95() const { return RecentQuantile(0.95); }
  double Max() const { return max_; }

 private:
  double RecentQuantile(double q) const {
    std::vector<double> v(samples_.begin(), samples_.begin() + size());
    std::sort(v.begin(), v.end());
    return Quantile(v, q);
  }
  std::array<double, N> samples_{};
  std::size_t count_ = 0;
  std::size_t missed_ = 0;
  double max_ = 0.0;
  double period_ms_;
};

}  // namespace rattle
