#include "optics/hmd.hpp"

#include <cmath>

#include "core/diagnostics.hpp"
#include "core/text.hpp"

namespace vrg::optics {

Magnifier thin_lens_magnifier(double focal_length_mm, double lens_to_panel_mm, double eye_relief_mm) {
  const double f = focal_length_mm, dp = lens_to_panel_mm;
  if (!(std::isfinite(f) && f > 0))
    throw InputError("focal_length_mm (" + short_number(f) + ") must be a positive length");
  if (!(std::isfinite(dp) && dp > 0))
    throw InputError("lens_to_panel_mm (" + short_number(dp) + ") must be a positive length");
  if (!(std::isfinite(eye_relief_mm) && eye_relief_mm >= 0))
    throw InputError("eye_relief_mm (" + short_number(eye_relief_mm) + ") must not be negative");
  // docs/stereo.md: d' -> f sends d and M to infinity, and d' > f forms a real (inverted) image instead of a
  // magnified virtual one. Tested on f - d' itself, the divisor, so no d' that rounds to f slips through.
  const double gap = f - dp;
  if (!(gap > 0))
    throw InputError("lens_to_panel_mm (" + short_number(dp, 12) + ") must be less than focal_length_mm (" +
                     short_number(f, 12) + "): " +
                     (gap == 0 ? "the virtual image would be at infinity"
                               : "the lens would form a real image, not a magnified virtual one"));
  // docs/stereo.md, Gaussian thin lens 1/d + 1/d' = 1/f with a virtual image: d = f·d'/(f - d'), M = f/(f - d').
  const double d = f * dp / gap, m = f / gap;
  if (!std::isfinite(d) || !std::isfinite(m))
    throw InputError("lens_to_panel_mm (" + short_number(dp) + ") is too close to focal_length_mm (" +
                     short_number(f) + "): the virtual image distance overflows");
  return {d, m, d + eye_relief_mm};  // D = d + e_r: the eye sits e_r behind the lens
}

}  // namespace vrg::optics
