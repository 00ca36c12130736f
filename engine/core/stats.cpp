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
  auto nearest_rank = [&](double q) { return v[std::max<size_t>(size_t(std::ceil(q * double(n))), 1) - 1]; };
  s.p95 = nearest_rank(0.95);
  s.p99 = nearest_rank(0.99);
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(n);
  return s;
}

}  // namespace vrg
