// Display geometry and visual angle (docs/optics.md).
#pragma once

#include <cstdint>

#include "core/format.hpp"
#include "optics/profile.hpp"

namespace vrg::optics {

struct ScreenSize {
  double width_mm, height_mm;
};

// Physical size of a screen of diagonal D inches with square pixels, aspect a = w_px/h_px.
ScreenSize screen_size_from_diagonal(double diagonal_in, uint32_t width_px, uint32_t height_px);
// Height of a screen of known width with square pixels: H = W/a.
double screen_height_from_width(double width_mm, uint32_t width_px, uint32_t height_px);

double pixel_pitch_mm(const DisplayProfile& p);                        // width_mm / width_px
double pixel_visual_angle_deg(double pitch_mm, double distance_mm);    // 2·atan(p/(2d))
double display_mar_deg(double pitch_mm, double distance_mm);           // 2·VA: one cycle spans two pixels (docs/foveation.md)
double eccentricity_deg(double dx_mm, double dy_mm, double distance_mm);  // exact atan(sqrt(x²+y²)/d)

// The on-axis pixel as the eye sees it: desktop, the physical pitch at the viewer distance; headset, the pixel
// magnified M times on the virtual image at D from the eye (docs/stereo.md). Feed it to pixel_visual_angle_deg.
struct PixelView {
  double pitch_mm, distance_mm;
};
PixelView pixel_view(const DisplayProfile& p);

// Desktop: the full screen; headset: each eye sees half the panel width, full height.
Extent eye_resolution(const DisplayProfile& p);

}  // namespace vrg::optics
