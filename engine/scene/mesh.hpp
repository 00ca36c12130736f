// An indexed triangle mesh in millimetres, as the scene renderer uploads it (docs/shading.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace vrg::scene {

struct Mesh {
  std::vector<glm::vec3> positions;  // mm
  std::vector<glm::vec3> normals;    // unit, outward, one per position
  std::vector<uint32_t> indices;     // triangles, counter-clockwise seen from outside
  glm::vec3 bounds_min{0}, bounds_max{0};
  size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace vrg::scene
