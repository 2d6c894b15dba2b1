#pragma once
// Minimal wall-clock benchmarking: time a callable many times and report n / p50 / p95 / max in
// milliseconds, as `make bench` collects them into results/bench/bench.json
// (docs/tests-and-benchmarks.md, "Benchmarks").

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rattle_core/timing.h"

namespace rattle {

struct BenchStats {
  int n = 0;
  double p50_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
  std::map<std::string, double> extra;  // component-specific figures
  bool timing = true;                   // false: a figure that is not a timing (only `extra` is written)
};

// Percentile summary of samples in milliseconds.
inline BenchStats Summarize(std::vector<double> samples_ms) {
  BenchStats s;
  if (samples_ms.empty()) return s;
  std::sort(samples_ms.begin(), samples_ms.end());
  s.n = static_cast<int>(samples_ms.size());
  s.p50_ms = Quantile(samples_ms, 0.50);
  s.p95_ms = Quantile(samples_ms, 0.95);
  s.max_ms = samples_ms.back();
  return s;
}

// Runs `fn` `warmup` times untimed, then `n` times, each timed individually (batch of `inner` calls
// per sample for sub-microsecond work; the sample is the per-call mean).
template <typename Fn>
BenchStats TimeIt(int n, int inner, int warmup, Fn&& fn) {
  using Clock = std::chrono::steady_clock;
  for (int i = 0; i < warmup; ++i) fn();
  std::vector<double> samples;
  samples.reserve(n);
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    for (int k = 0; k < inner; ++k) fn();
    samples.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / inner);
  }
  return Summarize(std::move(samples));
}

// Writes {"name": {"n":..., "p50_ms":..., ...extra}, ...} to `path` and prints a table.
inline bool WriteBenchJson(const std::map<std::string, BenchStats>& results, const std::string& path) {
  std::printf("%-28s %8s %12s %12s %12s\n", "component", "n", "p50_ms", "p95_ms", "max_ms");
  for (const auto& kv : results) {
    if (kv.second.timing) {
      std::printf("%-28s %8d %12.6f %12.6f %12.6f\n", kv.first.c_str(), kv.second.n, kv.second.p50_ms, kv.second.p95_ms,
                  kv.second.max_ms);
    }
    for (const auto& e : kv.second.extra)
      std::printf("%-28s   %s = %.6g\n", kv.first.c_str(), e.first.c_str(), e.second);
  }
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "{\n");
  std::size_t i = 0;
  for (const auto& kv : results) {
    const BenchStats& s = kv.second;
    std::fprintf(f, "  \"%s\": {", kv.first.c_str());
    const char* sep = "";
    if (s.timing) {
      std::fprintf(f, "\"n\": %d, \"p50_ms\": %.9g, \"p95_ms\": %.9g, \"max_ms\": %.9g", s.n, s.p50_ms, s.p95_ms,
                   s.max_ms);
      sep = ", ";
    }
    for (const auto& e : s.extra) {
      std::fprintf(f, "%s\"%s\": %.9g", sep, e.first.c_str(), e.second);
      sep = ", ";
    }
    std::fprintf(f, "}%s\n", ++i < results.size() ? "," : "");
  }
  std::fprintf(f, "}\n");
  return std::fclose(f) == 0;
}

}  // namespace rattle
