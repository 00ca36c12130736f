// Vulkan projection matrices built directly (docs/stereo.md, docs/depth.md).
#pragma once

#include <glm/glm.hpp>

#include "optics/depth.hpp"
#include "optics/stereo.hpp"

namespace vrg::optics {

// Clip space as Vulkan reads it: x right, y DOWN (the frustum's top maps to NDC y = -1), depth in [0, 1] per
// `mode`, w = axial view depth. far_mm is ignored by reversed_infinite. Throws vrg::InputError for near <= 0,
// far <= near (finite modes) or an empty frustum.
glm::dmat4 vulkan_projection(const Frustum& f, double far_mm, DepthMode mode);

}  // namespace vrg::optics
