// Summary statistics of a stream of values in bounded memory: the live tools' figures over runs of any length
// (hmdview's summary after hours at 90 Hz). The first kExact values are kept and summarized exactly (core/stats.hpp);
// past that they go into a histogram whose bins are 1e-4 wide in relative terms, so the median, p95 and p99 come out
// within 1e-4 of a value of the stream, by nearest rank. min, max, mean and count stay exact.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/stats.hpp"

namespace vrg {

class StreamSummary {
 public:
  static constexpr size_t kExact = size_t(1) << 16;

  void add(double value);  // NaN is left out
  Summary summary() const;
  size_t count() const { return count_; }

 private:
  void to_bins(double value);
  std::vector<double> exact_;
  std::vector<uint32_t> bins_;  // empty until exact_ fills
  double min_ = 0, max_ = 0, sum_ = 0;
  size_t count_ = 0;
};

}  // namespace vrg
