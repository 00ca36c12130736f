// Per-frame object transforms and the automatic tessellation level (scene.hpp documents both models).
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene.hpp"

namespace vrg::scene {

glm::dmat4 object_model(const Object& o, long long frame, double frame_time_s) {
  glm::dmat4 m = glm::translate(glm::dmat4(1), o.position);
  // The angle comes from the frame index, never from accumulated per-frame increments: no drift, reproducible.
  const double angle_deg = o.spin_deg_per_s * double(frame) * frame_time_s;
  if (angle_deg != 0 && glm::length(o.spin_axis) > 0)
    m = glm::rotate(m, glm::radians(angle_deg), glm::normalize(o.spin_axis));
  return glm::scale(m, glm::dvec3(o.scale));
}

int layer_tessellation(int level, double sampling_factor) {
  if (!(sampling_factor > 1.0)) return level;
  return std::max(1, int(std::lround(double(level) / sampling_factor)));
}

int auto_tessellation(double bounding_radius_mm, double view_distance_mm, double focal_px, double target_px) {
  if (view_distance_mm <= bounding_radius_mm) return 64;
  const double diameter_px = 2 * bounding_radius_mm * focal_px / view_distance_mm;
  const double patch_px = diameter_px / 4;  // a patch covers about a quarter of the teapot's width
  const double level = std::ceil(patch_px / target_px);
  if (!(level >= 1)) return 1;  // also NaN from a zero or negative target
  return int(std::min(level, 64.0));
}

}  // namespace vrg::scene
