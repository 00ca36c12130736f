// A CPU reference rasterizer for tests, independent of the GPU code: Vulkan's conventions written out once in
// double precision, so a rendered image can be compared pixel by pixel with what the rules say it should be.
//   Clip space (docs/stereo.md): x right, y down, depth z/w in [0, 1]. Viewport: x_fb = (x_ndc + 1)·width/2,
//   y_fb = (y_ndc + 1)·height/2, so NDC (−1, −1) is the top-left corner; pixel (x, y) samples (x + 0.5, y + 0.5).
//   Coverage: the top-left rule of the Vulkan specification (a sample exactly on an edge belongs to the triangle
//   only if that edge is a top edge, horizontal with the triangle below it, or a left edge), so two triangles
//   sharing an edge never both cover a sample on it. Both windings are drawn (no culling).
//   Clipping: triangles with a vertex at w <= 0 are dropped whole (tests keep geometry in front of the eye);
//   fragments with depth outside [0, 1] are discarded, which for w > 0 is exactly clipping at the near and far
//   planes, since depth is affine in screen space.
//   Attributes: perspective-correct, b_k ∝ λ_k / w_k with λ the screen-space barycentrics; depth uses λ.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.hpp"

namespace vrg::test {

enum class DepthCompare { less, greater };  // greater: reversed Z, the nearest fragment has the largest depth

struct RasterImage {
  int width = 0, height = 0;
  std::vector<bool> covered;
  std::vector<double> depth;           // of the nearest fragment; ±infinity where not covered
  std::vector<glm::dvec3> attribute;   // interpolated from the caller's per-vertex array (0 if none given)
  std::vector<int64_t> triangle;       // index of the nearest triangle, −1 where not covered
  size_t at(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

namespace raster_detail {

// Twice the signed area of (a, b, p), positive when p is on the interior side of a→b for a positively
// oriented triangle (framebuffer y down).
inline double edge(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return (p.x - a.x) * (b.y - a.y) - (p.y - a.y) * (b.x - a.x);
}

// With that orientation a left edge runs downward and a top edge runs right to left.
inline bool top_left(const glm::dvec2& a, const glm::dvec2& b) {
  return b.y - a.y > 0 || (b.y == a.y && b.x - a.x < 0);
}

inline bool inside(double e, const glm::dvec2& a, const glm::dvec2& b) { return e > 0 || (e == 0 && top_left(a, b)); }

}  // namespace raster_detail

inline RasterImage rasterize(const scene::Mesh& mesh, const glm::dmat4& mvp, int width, int height,
                             DepthCompare compare = DepthCompare::less,
                             const std::vector<glm::vec3>& attribute = {}) {
  using namespace raster_detail;
  if (!attribute.empty() && attribute.size() != mesh.positions.size())
    throw std::invalid_argument("rasterize: one attribute per vertex expected");
  RasterImage img;
  img.width = width;
  img.height = height;
  const size_t n = size_t(width) * size_t(height);
  const double far_value = compare == DepthCompare::less ? std::numeric_limits<double>::infinity()
                                                         : -std::numeric_limits<double>::infinity();
  img.covered.assign(n, false);
  img.depth.assign(n, far_value);
  img.attribute.assign(n, glm::dvec3(0));
  img.triangle.assign(n, -1);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    uint32_t v[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    glm::dvec4 clip[3];
    glm::dvec2 s[3];
    bool behind = false;
    for (int k = 0; k < 3; ++k) {
      clip[k] = mvp * glm::dvec4(glm::dvec3(mesh.positions[v[k]]), 1.0);
      behind = behind || !(clip[k].w > 0);
      s[k] = {(clip[k].x / clip[k].w + 1) * width / 2, (clip[k].y / clip[k].w + 1) * height / 2};
    }
    if (behind) continue;
    double area = edge(s[0], s[1], s[2]);
    if (area == 0 || !std::isfinite(area)) continue;
    if (area < 0) {  // make the orientation positive; the fill rule is defined for that orientation
      std::swap(v[1], v[2]);
      std::swap(clip[1], clip[2]);
      std::swap(s[1], s[2]);
      area = -area;
    }
    const int x0 = std::max(0, int(std::floor(std::min({s[0].x, s[1].x, s[2].x}))) - 1);
    const int x1 = std::min(width - 1, int(std::ceil(std::max({s[0].x, s[1].x, s[2].x}))) + 1);
    const int y0 = std::max(0, int(std::floor(std::min({s[0].y, s[1].y, s[2].y}))) - 1);
    const int y1 = std::min(height - 1, int(std::ceil(std::max({s[0].y, s[1].y, s[2].y}))) + 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::dvec2 p{x + 0.5, y + 0.5};
        const double e0 = edge(s[1], s[2], p), e1 = edge(s[2], s[0], p), e2 = edge(s[0], s[1], p);
        if (!inside(e0, s[1], s[2]) || !inside(e1, s[2], s[0]) || !inside(e2, s[0], s[1])) continue;
        const double l[3] = {e0 / area, e1 / area, e2 / area};
        const double z = l[0] * clip[0].z / clip[0].w + l[1] * clip[1].z / clip[1].w + l[2] * clip[2].z / clip[2].w;
        if (z < 0 || z > 1) continue;
        const size_t i = img.at(x, y);
        if (compare == DepthCompare::less ? !(z < img.depth[i]) : !(z > img.depth[i])) continue;
        img.covered[i] = true;
        img.depth[i] = z;
        img.triangle[i] = int64_t(t);
        if (attribute.empty()) continue;
        double b[3], sum = 0;
        for (int k = 0; k < 3; ++k) sum += b[k] = l[k] / clip[k].w;
        glm::dvec3 a{0};
        for (int k = 0; k < 3; ++k) a += (b[k] / sum) * glm::dvec3(attribute[v[k]]);
        img.attribute[i] = a;
      }
  }
  return img;
}

// |a ∧ b| / |a ∨ b|; 1 when both are empty (they agree).
inline double intersection_over_union(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("intersection_over_union: sizes differ");
  size_t both = 0, either = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either == 0 ? 1.0 : double(both) / double(either);
}

}  // namespace vrg::test
