// StreamSummary (engine/core/stream_summary.hpp) against summarize() of the same values kept whole.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/stats.hpp"
#include "core/stream_summary.hpp"

using vrg::StreamSummary;
using vrg::Summary;

namespace {

// Frame times of a kind: 11 ms with a long tail, from a fixed linear congruential sequence.
std::vector<double> frame_times(size_t n) {
  uint64_t x = 12345;
  std::vector<double> v;
  for (size_t i = 0; i < n; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const double u = double(x >> 11) * 0x1p-53;
    v.push_back(11.0 + 2.0 * u + (u > 0.97 ? 40.0 * (u - 0.97) / 0.03 : 0.0));
  }
  return v;
}

// The nearest-rank value summarize() uses for p95 and p99, here for any q.
double nearest_rank(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::max<size_t>(size_t(std::ceil(q * double(v.size()))), 1) - 1];
}

}  // namespace

TEST_CASE("a stream summary is exact up to its limit, then within 1e-4 of the stream's own ranks") {
  const std::vector<double> few = frame_times(1000);
  StreamSummary small;
  for (double v : few) small.add(v);
  small.add(NAN);
  const Summary a = small.summary(), b = vrg::summarize(few);
  CHECK(a.count == 1000);
  CHECK(a.median == b.median);
  CHECK(a.p95 == b.p95);
  CHECK(a.p99 == b.p99);
  CHECK(a.mean == b.mean);

  const std::vector<double> many = frame_times(StreamSummary::kExact * 3);
  StreamSummary big;
  for (double v : many) big.add(v);
  const Summary s = big.summary(), want = vrg::summarize(many);
  CHECK(s.count == int(many.size()));
  CHECK(s.min == want.min);
  CHECK(s.max == want.max);
  CHECK(s.mean == Approx(want.mean).epsilon(1e-12));
  CHECK(std::abs(s.median / nearest_rank(many, 0.5) - 1) < 1e-4);
  CHECK(std::abs(s.p95 / want.p95 - 1) < 1e-4);
  CHECK(std::abs(s.p99 / want.p99 - 1) < 1e-4);
  // Values at and beyond the bins' ends stay within the exact min and max.
  StreamSummary ends;
  for (size_t i = 0; i <= StreamSummary::kExact; ++i) ends.add(i % 2 ? 1e9 : 0.0);  // one more 0 than 1e9
  CHECK(ends.summary().median == 0.0);
  CHECK(ends.summary().p99 == 1e9);
  ends.add(INFINITY);
  CHECK(ends.summary().max == INFINITY);
}
