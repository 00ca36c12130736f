#include "scene/bezier.hpp"

#include <cmath>

namespace vrg::scene {
namespace {

// Cubic Bernstein basis B_k(t) = C(3,k)·t^k·(1−t)^(3−k) and its derivative.
std::array<double, 4> bernstein(double t) {
  const double s = 1 - t;
  return {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
}

std::array<double, 4> bernstein_derivative(double t) {
  const double s = 1 - t;
  return {-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t};
}

glm::dvec3 blend(const BezierPatch& cp, const std::array<double, 4>& bu, const std::array<double, 4>& bv) {
  glm::dvec3 p{0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p += bu[size_t(i)] * bv[size_t(j)] * cp[size_t(4 * i + j)];
  return p;
}

// Relative size below which a partial derivative counts as vanished: the data's round-off is about 1e-16.
constexpr double vanished = 1e-9;

}  // namespace

glm::dvec3 bezier_point(const BezierPatch& cp, double u, double v) { return blend(cp, bernstein(u), bernstein(v)); }

glm::dvec3 bezier_du(const BezierPatch& cp, double u, double v) {
  return blend(cp, bernstein_derivative(u), bernstein(v));
}

glm::dvec3 bezier_dv(const BezierPatch& cp, double u, double v) {
  return blend(cp, bernstein(u), bernstein_derivative(v));
}

glm::dvec3 bezier_duv(const BezierPatch& cp, double u, double v) {
  return blend(cp, bernstein_derivative(u), bernstein_derivative(v));
}

bool bezier_edge_collapsed(const BezierPatch& cp, int edge) {
  for (int k = 1; k < 4; ++k) {
    const int first = edge == 0 ? 0 : edge == 1 ? 12 : edge == 2 ? 0 : 3;
    const int step = edge < 2 ? 1 : 4;  // along v for the u edges, along u for the v edges
    if (cp[size_t(first + k * step)] != cp[size_t(first)]) return false;
  }
  return true;
}

glm::dvec3 bezier_normal(const BezierPatch& cp, double u, double v) {
  const glm::dvec3 pu = bezier_du(cp, u, v), pv = bezier_dv(cp, u, v);
  const double lu = glm::length(pu), lv = glm::length(pv);
  glm::dvec3 n{0};
  if (lv < vanished * lu) n = (u < 0.5 ? 1.0 : -1.0) * glm::cross(pu, bezier_duv(cp, u, v));  // collapsed u edge
  else if (lu < vanished * lv) n = (v < 0.5 ? 1.0 : -1.0) * glm::cross(bezier_duv(cp, u, v), pv);  // v edge
  else n = glm::cross(pu, pv);
  if (glm::length(n) > vanished * lu * lv) return glm::normalize(n);
  // Last resort (parallel partials): the normal a step of 1e-4 towards the patch centre, where it is regular.
  const double su = u + (u < 0.5 ? 1e-4 : -1e-4), sv = v + (v < 0.5 ? 1e-4 : -1e-4);
  return glm::normalize(glm::cross(bezier_du(cp, su, sv), bezier_dv(cp, su, sv)));
}

}  // namespace vrg::scene
