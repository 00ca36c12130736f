// Tessellation of the teapot patches (docs/shading.md).
#include "scene/teapot.hpp"

#include <stdexcept>
#include <string>

#include "scene/bezier.hpp"

namespace vrg::scene {
namespace {

// Z up to Y up, a proper rotation (−90° about x), so windings and cross products keep their sense.
glm::dvec3 z_up_to_y_up(const glm::dvec3& d) { return {d.x, d.z, -d.y}; }

// The point a collapsed edge shrinks to, taken from the control points so every vertex there is bit-identical
// (the Bernstein sum gives the same point only up to round-off, and degenerate triangles are found by equality).
bool snap_to_collapsed_edge(const BezierPatch& cp, int i, int j, int level, glm::dvec3& out) {
  const struct { bool on; int edge, corner; } edges[] = {
      {i == 0, 0, 0}, {i == level, 1, 12}, {j == 0, 2, 0}, {j == level, 3, 3}};
  for (const auto& e : edges)
    if (e.on && bezier_edge_collapsed(cp, e.edge)) {
      out = cp[size_t(e.corner)];
      return true;
    }
  return false;
}

void append_patch(const BezierPatch& cp, int level, double scale_mm, Mesh& mesh) {
  const uint32_t base = uint32_t(mesh.positions.size());
  for (int i = 0; i <= level; ++i)
    for (int j = 0; j <= level; ++j) {
      const double u = double(i) / level, v = double(j) / level;
      glm::dvec3 p;
      if (!snap_to_collapsed_edge(cp, i, j, level, p)) p = bezier_point(cp, u, v);
      // Every patch of the data has ∂P/∂u × ∂P/∂v pointing into the teapot (one convention for all 32; the
      // tests check outwardness independently), so the outward normal is its negation.
      const glm::dvec3 n = -bezier_normal(cp, u, v);
      mesh.positions.push_back(glm::vec3(teapot_to_model(p, scale_mm)));
      mesh.normals.push_back(glm::vec3(z_up_to_y_up(n)));
    }
  auto at = [&](int i, int j) { return base + uint32_t(i * (level + 1) + j); };
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
    const auto& P = mesh.positions;
    if (P[a] == P[b] || P[b] == P[c] || P[c] == P[a]) return;  // zero area beside a collapsed edge
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  };
  // Outward is ∂P/∂v × ∂P/∂u, so going +v then +u is counter-clockwise seen from outside.
  for (int i = 0; i < level; ++i)
    for (int j = 0; j < level; ++j) {
      emit(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      emit(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
}

}  // namespace

glm::dvec3 teapot_to_model(const glm::dvec3& data_point, double scale_mm) {
  return z_up_to_y_up(data_point) * scale_mm;
}

Mesh tessellate_teapot(int level, double scale_mm) {
  if (level < 1 || level > 64)
    throw std::invalid_argument("teapot tessellation level must be in 1..64, got " + std::to_string(level));
  const auto& patches = teapot_patches();
  Mesh mesh;
  const size_t per_patch = size_t(level + 1) * size_t(level + 1);
  mesh.positions.reserve(patches.size() * per_patch);
  mesh.normals.reserve(patches.size() * per_patch);
  mesh.indices.reserve(patches.size() * size_t(level) * size_t(level) * 6);
  for (const auto& cp : patches) append_patch(cp, level, scale_mm, mesh);
  mesh.bounds_min = mesh.bounds_max = mesh.positions.front();
  for (const glm::vec3& p : mesh.positions) {
    mesh.bounds_min = glm::min(mesh.bounds_min, p);
    mesh.bounds_max = glm::max(mesh.bounds_max, p);
  }
  return mesh;
}

}  // namespace vrg::scene
