// The Utah teapot (Newell, 1975): 32 bicubic Bezier patches, tessellated with exact normals (docs/shading.md).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.hpp"

namespace vrg::scene {

// The 32 patches of the embedded data, control points row-major (u major) as in the data, in data units (Z up).
const std::vector<std::array<glm::dvec3, 16>>& teapot_patches();

// Parses text in the data file's format (comment lines starting with '#', the patch count, one line of 16
// one-based control-point indices per patch, the point count, one line 'x,y,z' per point). Throws
// vrg::InputError naming `name:LINE` on any deviation, so a damaged data file fails loudly, not as a bad mesh.
std::vector<std::array<glm::dvec3, 16>> parse_teapot_patches(std::string_view text, const std::string& name);

// Tessellates each patch into level x level quads (two triangles each) over a uniform (u, v) grid: (level+1)²
// vertices per patch, vertex (i, j) at u = i/level, v = j/level, index patch·(level+1)² + i·(level+1) + j.
// The 8 patches with a collapsed edge (lid knob top, bottom centre) lose the `level` triangles of zero area next
// to it, so there are 32·2·level² − 8·level triangles. Normals: bezier_normal (exact, with the pole limit),
// oriented outward. Scaled by `scale_mm` per data unit (10: about 64 mm from handle to spout) and rotated from
// the data's Z up to Y up, (x, y, z) → (x, z, −y), which keeps the spout toward +x. The data's origin (the
// centre of the base) stays the origin. level must be in [1, 64] (std::invalid_argument otherwise).
Mesh tessellate_teapot(int level, double scale_mm = 10.0);

// The data-to-model transform of tessellate_teapot, for tests and tools: scale then Z-up to Y-up.
glm::dvec3 teapot_to_model(const glm::dvec3& data_point, double scale_mm);

}  // namespace vrg::scene
