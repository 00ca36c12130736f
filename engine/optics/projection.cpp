#include "optics/projection.hpp"

#include <cmath>

#include "core/diagnostics.hpp"
#include "core/text.hpp"

namespace vrg::optics {
namespace {

// Clip depth is z_c = A·z_view + B over w = -z_view = z; with z_view = -z that is d = -A + B/z. Matching the closed
// forms of docs/depth.md term by term gives A and B per mode.
struct DepthRow {
  double a, b;
};

DepthRow depth_row(double n, double f, DepthMode mode) {
  switch (mode) {
    case DepthMode::standard: return {f / (n - f), n * f / (n - f)};  // d = f/(f - n) - n·f/((f - n)·z)
    case DepthMode::reversed: return {n / (f - n), n * f / (f - n)};  // d = n·f/((f - n)·z) - n/(f - n)
    case DepthMode::reversed_infinite: return {0.0, n};              // d = n/z
  }
  return {0, 0};
}

}  // namespace

glm::dmat4 vulkan_projection(const Frustum& fr, double far_mm, DepthMode mode) {
  const double n = fr.near, f = far_mm;
  if (!(std::isfinite(n) && n > 0)) throw InputError("the near plane (" + short_number(n) + " mm) must be positive");
  if (mode != DepthMode::reversed_infinite && !(std::isfinite(f) && f > n))
    throw InputError("the far plane (" + short_number(f) + " mm) must be finite and beyond the near plane (" +
                     short_number(n) + " mm); use reversed_infinite for no far plane");
  if (!(fr.right > fr.left && fr.top > fr.bottom))
    throw InputError("the frustum is empty: left < right and bottom < top are required");
  const double w = fr.right - fr.left, h = fr.top - fr.bottom;
  const DepthRow dr = depth_row(n, f, mode);
  // docs/stereo.md: the off-axis perspective matrix from l, r, b, t, n, built for Vulkan directly: the y row
  // is negated (Vulkan's NDC y points down) and the depth row maps to [0, 1]. GLM is column-major: m[col][row].
  glm::dmat4 m(0.0);
  m[0][0] = 2 * n / w;
  m[2][0] = (fr.right + fr.left) / w;
  m[1][1] = -2 * n / h;
  m[2][1] = -(fr.top + fr.bottom) / h;
  m[2][2] = dr.a;
  m[3][2] = dr.b;
  m[2][3] = -1;  // w = -z_view, the axial depth
  return m;
}

}  // namespace vrg::optics
