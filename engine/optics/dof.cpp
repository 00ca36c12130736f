#include "optics/dof.hpp"

#include <cmath>
#include <limits>

namespace vrg::optics {
namespace {
// 1/z with every distance that is not a positive finite number read as infinitely far (docs/dof.md:
// NaN or Inf in an input depth is treated as far).
double inverse_distance(double z) { return std::isfinite(z) && z > 0 ? 1.0 / z : 0.0; }
}  // namespace

double coc_diameter_mm(double pupil_mm, double focus_mm, double z_mm) {
  if (!std::isfinite(focus_mm)) return pupil_mm > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  // A·|z − d_f|/z = A·|1 − d_f/z| = A·d_f·|1/d_f − 1/z|.
  return pupil_mm * std::fabs(1.0 - focus_mm * inverse_distance(z_mm));
}

double coc_radius_px(double pupil_mm, double focus_mm, double z_mm, double screen_mm, double pitch_mm) {
  const double angle = pupil_mm * std::fabs(inverse_distance(z_mm) - inverse_distance(focus_mm));
  return 0.5 * angle * screen_mm / pitch_mm;
}

double euclidean_distance_mm(double axial_z_mm, const Frustum& f, double x_px, double y_px, double width,
                             double height) {
  // The pixel centre on the near plane (x right, y down in the image; the frustum's y is up).
  const double x = f.left + (f.right - f.left) * (x_px + 0.5) / width;
  const double y = f.top - (f.top - f.bottom) * (y_px + 0.5) / height;
  const double tx = x / f.near, ty = y / f.near;
  return axial_z_mm * std::sqrt(1.0 + tx * tx + ty * ty);
}

}  // namespace vrg::optics
