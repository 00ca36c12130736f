// HMD image formation: the thin-lens magnifier (docs/stereo.md).
#pragma once

namespace vrg::optics {

struct Magnifier {
  double image_distance_mm;  // d: virtual image in front of the lens
  double magnification;      // M
  double eye_to_image_mm;    // D = d + e_r
};

// Throws vrg::InputError naming the fields when lens_to_panel >= focal (d' -> f sends d and M to infinity, d' > f
// makes a real image), or a length is not positive (eye relief may be 0). Never returns inf or nan.
Magnifier thin_lens_magnifier(double focal_length_mm, double lens_to_panel_mm, double eye_relief_mm);

}  // namespace vrg::optics
