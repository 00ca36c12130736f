// Bicubic Bezier patches: evaluation, analytic partial derivatives and the surface normal (docs/shading.md: the
// Utah teapot is 32 such patches). Double precision, so the tessellation's error is the float storage only.
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace vrg::scene {

// Control points row-major, u major: point (i, j) is cp[4·i + j], i along u, j along v.
using BezierPatch = std::array<glm::dvec3, 16>;

glm::dvec3 bezier_point(const BezierPatch& cp, double u, double v);
glm::dvec3 bezier_du(const BezierPatch& cp, double u, double v);   // ∂P/∂u
glm::dvec3 bezier_dv(const BezierPatch& cp, double u, double v);   // ∂P/∂v
glm::dvec3 bezier_duv(const BezierPatch& cp, double u, double v);  // ∂²P/∂u∂v

// The unit normal along ∂P/∂u × ∂P/∂v (not yet oriented outward: the caller knows which side is out).
// Where a patch edge collapses to a point (the teapot's lid knob top and bottom centre), one of the partials
// vanishes on that edge and the cross product is zero. There we use its exact limit: on a collapsed u = 0 edge
// ∂P/∂v(u, v) = u·∂²P/∂u∂v(0, v) + O(u²), so the normal tends to ∂P/∂u × ∂²P/∂u∂v (sign flipped on a u = 1 edge,
// where the factor is −(1 − u)); likewise ∂²P/∂u∂v × ∂P/∂v on collapsed v edges. If even that vanishes, the
// normal of the point a small step towards the patch centre is used. The result is never zero or NaN for the
// teapot's patches.
glm::dvec3 bezier_normal(const BezierPatch& cp, double u, double v);

// True where the four control points of an edge coincide (edge 0: u = 0, 1: u = 1, 2: v = 0, 3: v = 1).
bool bezier_edge_collapsed(const BezierPatch& cp, int edge);

}  // namespace vrg::scene
