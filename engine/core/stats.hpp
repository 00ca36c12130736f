// Summary statistics of repeated timings (benchmarks quote medians; docs/design.md).
#pragma once

#include <vector>

namespace vrg {

struct Summary {
  double median = 0, p95 = 0, min = 0, max = 0;
  int count = 0;
};

// Median (mean of the middle two for an even count), p95 by nearest rank, min, max. Empty input gives zeros.
Summary summarize(std::vector<double> values);

}  // namespace vrg
