// Vulkan depth mappings and their closed-form inverses (docs/depth.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vrg::optics {

// reversed is the default (docs/depth.md, precision): float32 keeps about 1e-7 relative precision at every depth.
enum class DepthMode { reversed, standard, reversed_infinite };

const char* depth_mode_name(DepthMode m);  // "reversed" | "standard" | "reversed_infinite"
const std::vector<std::string>& depth_mode_names();  // all three, the default (reversed) first
std::optional<DepthMode> parse_depth_mode(const std::string& name);

// z: axial view depth in mm (distance along the camera's -z axis, > 0), not the Euclidean distance.
// standard: near -> 0, far -> 1; reversed: near -> 1, far -> 0; reversed_infinite: d = n/z (far ignored).
double depth_from_view(double z_mm, double near_mm, double far_mm, DepthMode mode);
// The closed-form inverse, never an inverse matrix (docs/depth.md). reversed_infinite at d = 0 gives +inf: the far plane.
double view_from_depth(double d, double near_mm, double far_mm, DepthMode mode);

// Inverse view depth is affine in the stored depth for every mapping: 1/z = scale·d + offset (mm⁻¹). A shader that
// needs only 1/z (the circle of confusion is A·|1/z − 1/d_f| in angle) gets it with one fma and no division.
struct InverseDepth {
  double scale, offset;
  double operator()(double d) const { return scale * d + offset; }
};
InverseDepth inverse_depth(double near_mm, double far_mm, DepthMode mode);

}  // namespace vrg::optics
