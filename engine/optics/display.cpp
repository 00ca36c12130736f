#include "optics/display.hpp"

#include <cmath>
#include <numbers>

#include "optics/hmd.hpp"

namespace vrg::optics {
namespace {
double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }
}  // namespace

ScreenSize screen_size_from_diagonal(double diagonal_in, uint32_t width_px, uint32_t height_px) {
  // docs/optics.md, display geometry: W = 25.4·D / sqrt(1 + 1/a²), H = W/a, from W² + H² = (25.4·D)² with H = W/a.
  const double a = double(width_px) / double(height_px);
  const double w = 25.4 * diagonal_in / std::sqrt(1.0 + 1.0 / (a * a));
  return {w, w / a};
}

double screen_height_from_width(double width_mm, uint32_t width_px, uint32_t height_px) {
  // H = W/a (docs/optics.md): square pixels.
  return width_mm * double(height_px) / double(width_px);
}

double pixel_pitch_mm(const DisplayProfile& p) { return p.width_mm / double(p.width_px); }  // docs/optics.md: p = W/w_px

double pixel_visual_angle_deg(double pitch_mm, double distance_mm) {
  // docs/optics.md: VA = 2·atan(p/(2d)), the exact angle of a pixel centred on the eye's axis.
  return degrees(2.0 * std::atan(pitch_mm / (2.0 * distance_mm)));
}

double display_mar_deg(double pitch_mm, double distance_mm) {
  // docs/foveation.md: the display resolves at best ω* = 2·VA, since one cycle needs two pixels.
  return 2.0 * pixel_visual_angle_deg(pitch_mm, distance_mm);
}

double eccentricity_deg(double dx_mm, double dy_mm, double distance_mm) {
  // docs/optics.md: e = atan(sqrt(x²+y²)/d), exact; the small-angle r·VA drifts at wide fields. hypot avoids overflow.
  return degrees(std::atan(std::hypot(dx_mm, dy_mm) / distance_mm));
}

PixelView pixel_view(const DisplayProfile& p) {
  const double pitch = pixel_pitch_mm(p);
  if (p.kind == DisplayKind::desktop) return {pitch, p.viewer_distance_mm};
  // docs/stereo.md: the lens magnifies the panel M times into a virtual image D from the eye.
  const Magnifier m = thin_lens_magnifier(p.focal_length_mm, p.lens_to_panel_mm, p.eye_relief_mm);
  return {pitch * m.magnification, m.eye_to_image_mm};
}

Extent eye_resolution(const DisplayProfile& p) {
  if (p.kind == DisplayKind::desktop) return {p.width_px, p.height_px};
  return {p.width_px / 2, p.height_px};  // each eye sees its half of the panel (docs/stereo.md)
}

}  // namespace vrg::optics
