// CPU reference implementations for tests, in double precision, straight from the formulas (docs/design.md, quality bar).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/image.hpp"

namespace vrg::test {

// Separable Gaussian with clamp-to-edge addressing: exp(-d²/(2σ²)) over |d| <= radius, normalised to sum 1.
// Written independently of engine/optics so the test checks the pass against the formula, not against itself.
inline std::vector<double> reference_gaussian(const io::ImageF& src, double sigma, int radius) {
  std::vector<double> w(size_t(2 * radius + 1));
  double sum = 0;
  for (int d = -radius; d <= radius; ++d) {
    w[size_t(d + radius)] = sigma > 0 ? std::exp(-double(d * d) / (2 * sigma * sigma)) : (d == 0 ? 1.0 : 0.0);
    sum += w[size_t(d + radius)];
  }
  for (double& x : w) x /= sum;
  const int W = int(src.width), H = int(src.height), C = src.channels;
  std::vector<double> tmp(size_t(W) * H * C), out(size_t(W) * H * C);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < C; ++c) {
        double a = 0;
        for (int d = -radius; d <= radius; ++d)
          a += w[size_t(d + radius)] * src.at(uint32_t(std::clamp(x + d, 0, W - 1)), uint32_t(y), c);
        tmp[(size_t(y) * W + x) * C + c] = a;
      }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < C; ++c) {
        double a = 0;
        for (int d = -radius; d <= radius; ++d)
          a += w[size_t(d + radius)] * tmp[(size_t(std::clamp(y + d, 0, H - 1)) * W + x) * C + c];
        out[(size_t(y) * W + x) * C + c] = a;
      }
  return out;
}

// One unit in the last place of a half float at the magnitude of v (normal range).
inline double half_ulp(double v) {
  const double a = std::max(std::fabs(v), 6.103515625e-05);  // smallest normal half
  return std::ldexp(1.0, int(std::floor(std::log2(a))) - 10);
}

}  // namespace vrg::test
