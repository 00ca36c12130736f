#include "optics/gaussian.hpp"

#include <cmath>
#include <numbers>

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
    // (d/σ)² rather than d²/σ²: for a tiny σ, σ² underflows to 0 and 0/0 would make every weight NaN, while d/σ
    // only grows to infinity, so the kernel tends to the identity as σ → 0, as it should.
    const double z = double(d) / sigma_px;
    w[d] = std::exp(-0.5 * z * z);
    sum += d == 0 ? w[d] : 2.0 * w[d];
  }
  for (double& x : w) x /= sum;
  return w;
}

std::vector<double> binomial_half_kernel(int radius) {
  std::vector<double> w(size_t(radius) + 1);
  // C(2r, r + d) / 4^r, computed as a product to stay exact in double for small r.
  for (int d = 0; d <= radius; ++d) {
    double c = 1;
    for (int k = 1; k <= radius - d; ++k) c = c * (2 * radius - k + 1) / k;
    w[size_t(d)] = c / std::pow(4.0, radius);
  }
  return w;
}

double gaussian_sigma_for_half_response(double cutoff_cycles_per_px) {
  return std::sqrt(std::log(2.0) / 2.0) / (std::numbers::pi * cutoff_cycles_per_px);
}

}  // namespace vrg::optics
