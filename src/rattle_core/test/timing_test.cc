// One quantile rule for node diagnostics and benchmarks.
#include "rattle_core/timing.h"

#include <gtest/gtest.h>

#include "rattle_core/bench.h"

namespace {

TEST(Timing, QuantileIsTheNearestRank) {
  const std::vector<double> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  EXPECT_DOUBLE_EQ(rattle::Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(rattle::Quantile(v, 0.5), 6.0);
  EXPECT_DOUBLE_EQ(rattle::Quantile(v, 0.95), 11.0);  // round(0.95 * 10) = 10
  EXPECT_DOUBLE_EQ(rattle::Quantile(v, 1.0), 11.0);
  EXPECT_DOUBLE_EQ(rattle::Quantile({}, 0.5), 0.0);
}

TEST(Timing, RingAndBenchAgree) {
  rattle::TimingRing<64> ring(5.0);
  std::vector<double> samples;
  for (int i = 0; i < 40; ++i) {
    const double ms = (i * 37) % 11 + 0.5;
    ring.Add(ms);
    samples.push_back(ms);
  }
  const rattle::BenchStats stats = rattle::Summarize(samples);
  EXPECT_DOUBLE_EQ(ring.P50(), stats.p50_ms);
  EXPECT_DOUBLE_EQ(ring.P95(), stats.p95_ms);
  EXPECT_DOUBLE_EQ(ring.Max(), stats.max_ms);
  EXPECT_EQ(ring.count(), 40u);
  std::size_t over = 0;
  for (double s : samples) over += s > 5.0;
  EXPECT_EQ(ring.missed(), over);
}

TEST(Timing, RingKeepsTheLastN) {
  rattle::TimingRing<4> ring;
  for (double ms : {100.0, 100.0, 1.0, 2.0, 3.0, 4.0}) ring.Add(ms);
  EXPECT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring.count(), 6u);
  EXPECT_DOUBLE_EQ(ring.P95(), 4.0);    // the old 100s are gone from the quantiles ...
  EXPECT_DOUBLE_EQ(ring.Max(), 100.0);  // ... not from the maximum
}

}  // namespace
