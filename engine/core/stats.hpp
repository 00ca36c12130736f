// Summary statistics of repeated timings (benchmarks quote medians; docs/design.md).
#pragma once

#include <vector>

namespace vrg {

struct Summary {
  double median = 0, p95 = 0, p99 = 0, min = 0, max = 0, mean = 0;
  int count = 0;
};

// Median (mean of the middle two for an even count), p95 and p99 by nearest rank, min, max, mean. Empty input
// gives zeros.
Summary summarize(std::vector<double> values);

}  // namespace vrg
