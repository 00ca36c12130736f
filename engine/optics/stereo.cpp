#include "optics/stereo.hpp"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/diagnostics.hpp"
#include "optics/hmd.hpp"
#include "core/text.hpp"

namespace vrg::optics {
namespace {

// The eye's x offset from the display centre: the left eye sits at -IPD/2 (docs/stereo.md).
double eye_offset_mm(Eye eye, double ipd_mm) {
  return eye == Eye::left ? -ipd_mm / 2 : eye == Eye::right ? ipd_mm / 2 : 0.0;
}

Frustum desktop_frustum(const DisplayProfile& p, Eye eye, double n) {
  // docs/stereo.md, off-axis frustum: the screen edges ±W/2 seen from an eye at x_e, scaled to the near
  // plane by n/d. With x_e = -IPD/2 this is l = -n(W - IPD)/(2d), r = n(W + IPD)/(2d), and mirrored for the right.
  const double xe = eye_offset_mm(eye, p.ipd_mm), k = n / p.viewer_distance_mm;
  const double t = k * p.height_mm / 2;
  return {k * (-p.width_mm / 2 - xe), k * (p.width_mm / 2 - xe), -t, t, n};
}

Frustum headset_left_frustum(const DisplayProfile& p, double n) {
  // docs/stereo.md: the left half-panel [-w'/2, 0] is imaged M times about the lens axis onto a virtual image D from the
  // eye. Relative to the lens axis (at -s/2) the half-panel spans [(s - w')/2, s/2]. The eye (at -IPD/2) may sit
  // delta = (s - IPD)/2 off that axis; with s = IPD (the assumption of docs/stereo.md) this is exactly
  // t = n·M·h'/(2D), r = n·M·(IPD/2)/D, l = -n·M·(w' - IPD)/(2D).
  const Magnifier m = thin_lens_magnifier(p.focal_length_mm, p.lens_to_panel_mm, p.eye_relief_mm);
  const double s = p.lens_separation_mm, delta = (s - p.ipd_mm) / 2, k = n / m.eye_to_image_mm;
  const double t = k * m.magnification * p.height_mm / 2;
  return {k * (m.magnification * (s - p.width_mm) / 2 - delta), k * (m.magnification * s / 2 - delta), -t, t, n};
}

}  // namespace

Frustum eye_frustum(const DisplayProfile& p, Eye eye, double near_mm) {
  if (!(std::isfinite(near_mm) && near_mm > 0))
    throw InputError("the near plane (" + short_number(near_mm) + " mm) must be a positive distance");
  if (p.kind == DisplayKind::desktop) return desktop_frustum(p, eye, near_mm);
  const Frustum l = headset_left_frustum(p, near_mm);
  if (eye != Eye::right) return l;
  return {-l.right, -l.left, l.bottom, l.top, l.near};  // the right eye mirrors the left (docs/stereo.md)
}

glm::dvec2 lens_center_uv(const DisplayProfile& p, Eye eye) {
  if (p.kind == DisplayKind::desktop) return {0.5 + eye_offset_mm(eye, p.ipd_mm) / p.width_mm, 0.5};
  // docs/stereo.md: the lens axis is s/2 from the panel centre, i.e. (w' - s)/2 from the left half's left edge.
  const double u = p.lens_separation_mm / p.width_mm;
  return {eye == Eye::right ? u : 1.0 - u, 0.5};
}

FieldOfView field_of_view(const Frustum& f) {
  auto deg = [&](double extent) { return std::atan(extent / f.near) * 180.0 / std::numbers::pi; };
  return {deg(-f.left), deg(f.right), deg(f.top), deg(-f.bottom)};
}

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
  const glm::dvec3 forward = target - eye;
  if (!(glm::length(forward) > 0)) throw InputError("look_at: the eye and the target are the same point");
  const glm::dvec3 fwd = glm::normalize(forward);
  const glm::dvec3 side = glm::cross(fwd, up);
  if (!(glm::length(side) > 1e-12 * glm::length(up)))
    throw InputError("look_at: the up vector is parallel to the view direction");
  const glm::dvec3 s = glm::normalize(side), u = glm::cross(s, fwd);
  // The R·T(-e) of docs/stereo.md: rows of R are the camera's right, up and backward axes (it looks down -z).
  glm::dmat4 r(1.0);
  for (int i = 0; i < 3; ++i) {
    r[i][0] = s[i];
    r[i][1] = u[i];
    r[i][2] = -fwd[i];
  }
  return r * glm::translate(glm::dmat4(1.0), -eye);
}

glm::dmat4 eye_view(const glm::dmat4& head_view, Eye eye, double ipd_mm) {
  // docs/stereo.md: V_left = T(+IPD/2, 0, 0)·R·T(-e): moving the world right by IPD/2 puts the eye IPD/2 to the left.
  return glm::translate(glm::dmat4(1.0), glm::dvec3(-eye_offset_mm(eye, ipd_mm), 0, 0)) * head_view;
}

Frustum sub_frustum(const Frustum& f, vrg::Extent display, double x0, double y0, double x1, double y1) {
  const double w = f.right - f.left, h = f.top - f.bottom;
  Frustum s = f;
  s.left = f.left + w * x0 / display.width;
  s.right = f.left + w * x1 / display.width;
  s.top = f.top - h * y0 / display.height;
  s.bottom = f.top - h * y1 / display.height;
  return s;
}

}  // namespace vrg::optics
