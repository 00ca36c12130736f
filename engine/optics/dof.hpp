// Depth of field (docs/dof.md): the circle of confusion of a point at distance z for a pupil of diameter A
// focused at d_f, and the distances it is measured in. Linear depth from a depth buffer is view_from_depth
// (optics/depth.hpp, the closed forms; never an inverse matrix).
#pragma once

#include "optics/stereo.hpp"

namespace vrg::optics {

// Diameter on the focal plane of the blur disc of a point at distance z: c = A·|z − d_f|/z mm (EE267, docs/dof.md).
// z infinite (or non-finite, or <= 0: treated as infinitely far) gives the limit c = A; an infinite d_f gives
// infinity (the focal plane itself is at infinity: use the angular form below).
double coc_diameter_mm(double pupil_mm, double focus_mm, double z_mm);

// The same disc as an angle, A·|1/z − 1/d_f| radians, seen on a screen `screen_mm` away with pixels `pitch_mm`
// wide: its radius in pixels, 0.5·A·|1/z − 1/d_f|·screen/p. With the screen at the focal plane (screen = d_f)
// this is c/(2p), EE267's radius; it stays finite for z or d_f at infinity (1/∞ = 0), and is 0 for a pupil of 0.
double coc_radius_px(double pupil_mm, double focus_mm, double z_mm, double screen_mm, double pitch_mm);

// The Euclidean distance from the eye of the point at axial depth z seen through pixel centre (x, y) of a
// width x height image behind frustum f: z·sqrt(1 + tan²θx + tan²θy), the pixel's ray through the near plane.
double euclidean_distance_mm(double axial_z_mm, const Frustum& f, double x_px, double y_px, double width,
                             double height);

}  // namespace vrg::optics
