// Per-eye frusta and views with parallel axes (docs/stereo.md).
#pragma once

#include <glm/glm.hpp>

#include "core/format.hpp"
#include "optics/profile.hpp"

namespace vrg::optics {

enum class Eye { mono, left, right };

// Extents on the near plane in mm, in the eye's view space: x right, y up, looking down -z.
struct Frustum {
  double left, right, bottom, top, near;
};

// Desktop: the off-axis frustum of docs/stereo.md (mono: IPD 0, the eye on the screen's normal through its centre).
// Headset: docs/stereo.md's per-eye frustum through the thin-lens virtual image (mono: the left eye's frustum, what a
// single-eye preview shows). Throws vrg::InputError for near <= 0 or a headset whose lens makes no virtual image.
Frustum eye_frustum(const DisplayProfile& p, Eye eye, double near_mm);

// The frustum of the rectangle [x0, x1] x [y0, y1] of a `display`-sized image seen through `f`: x grows right from
// its left edge, y down from its top edge, and the rectangle may reach outside the image (a wider field). A pixel
// of a render of the rectangle has the ray of the same point of the image (foveation layers, docs/foveation.md;
// the render target for lens distortion, docs/distortion.md).
Frustum sub_frustum(const Frustum& f, vrg::Extent display, double x0, double y0, double x1, double y1);

// Where the eye's axis meets its viewport, u right and v down in [0, 1]. Headset (docs/stereo.md): the lens centre in
// the eye's half-panel, u = 1 - s/w' (left), s/w' (right), v = 0.5, with s the lens separation (mono: left).
// Desktop: the foot of the eye's axis on the full screen, u = 0.5 -+ IPD/(2W) (left, right), 0.5 for mono, v = 0.5.
glm::dvec2 lens_center_uv(const DisplayProfile& p, Eye eye);

// Angles of the frustum's edges from the eye's axis, positive on the named side (an edge across the axis is negative).
struct FieldOfView {
  double left_deg, right_deg, top_deg, bottom_deg;
};
FieldOfView field_of_view(const Frustum& f);

// Right-handed view matrix R·T(-e), camera looking down -z. Throws vrg::InputError when eye == target or up is
// parallel to the view direction (no orientation is defined).
glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

// docs/stereo.md: V_left = T(+IPD/2, 0, 0)·head, V_right = T(-IPD/2, 0, 0)·head, mono = head. Parallel axes, never toe-in.
glm::dmat4 eye_view(const glm::dmat4& head_view, Eye eye, double ipd_mm);

}  // namespace vrg::optics
