#include "optics/gaussian.hpp"

#include <cmath>

namespace vrg::optics {

int default_gaussian_radius(double sigma_px) { return int(std::ceil(3.0 * sigma_px)); }

std::vector<double> gaussian_half_kernel(double sigma_px, int radius_px) {
  std::vector<double> w(size_t(radius_px) + 1, 0.0);
  if (sigma_px <= 0.0 || radius_px == 0) {
    w[0] = 1.0;
    return w;
  }
  double sum = 0.0;
  for (int d = 0; d <= radius_px; ++d) {
    w[d] = std::exp(-double(d) * d / (2.0 * sigma_px * sigma_px));
    sum += d == 0 ? w[d] : 2.0 * w[d];
  }
  for (double& x : w) x /= sum;
  return w;
}

}  // namespace vrg::optics
