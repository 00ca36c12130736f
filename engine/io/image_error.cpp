#include "io/image_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vrg::io {

ImageError image_error(const ImageF& a, const ImageF& b, const std::function<bool(uint32_t, uint32_t)>& include) {
  ImageError r;
  const int colors = a.channels == 4 ? 3 : a.channels;
  double sq = 0, sum = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      if (include && !include(x, y)) continue;
      for (int c = 0; c < colors; ++c) {
        const double e = std::fabs(std::clamp(double(a.at(x, y, c)), 0.0, 1.0) - std::clamp(double(b.at(x, y, c)), 0.0, 1.0));
        r.max_abs = std::max(r.max_abs, e);
        sum += e;
        sq += e * e;
        ++r.values;
      }
    }
  const double n = double(r.values);
  r.mean_abs = r.values ? sum / n : std::nan("");
  r.psnr_db = r.values ? (sq > 0 ? 10 * std::log10(n / sq) : std::numeric_limits<double>::infinity()) : std::nan("");
  return r;
}

}  // namespace vrg::io
