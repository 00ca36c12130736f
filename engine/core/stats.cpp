#include "core/stats.hpp"

#include <algorithm>
#include <cmath>

namespace vrg {

Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  s.count = int(n);
  s.min = v.front();
  s.max = v.back();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  const size_t rank = size_t(std::ceil(0.95 * double(n)));
  s.p95 = v[std::max<size_t>(rank, 1) - 1];
  return s;
}

}  // namespace vrg
