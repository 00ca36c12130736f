// Lens distortion and lateral chromatic aberration (docs/distortion.md): the barrel pre-warp that cancels the
// lens, its slope, its inverse, the fold check and Cardboard's approximate inverse polynomial. Pure math: the
// per-pixel UV maps and meshes built from it live elsewhere, so that the shader stays generic.
#pragma once

#include "core/format.hpp"
#include "optics/stereo.hpp"

#include <array>
#include <optional>
#include <vector>

#include "optics/profile.hpp"

namespace vrg::optics {

enum class DistortionModel { none, polynomial, panotools };

// A lens warp for one color channel: the barrel pre-warp that cancels the lens (docs/distortion.md). For a panel point at
// radius r from the lens centre, the rendered image is sampled at r_s = r·g(r); chromatic aberration samples
// channel c at r_c = s_c·r_s.
struct LensWarp {
  DistortionModel model = DistortionModel::none;
  // polynomial: k1, k2, ... in g(r) = 1 + k1 r² + k2 r⁴ + ...; panotools: a, b, c, d in g(r) = a r³ + b r² + c r + d
  std::vector<double> k;
  // The unit of r in mm. polynomial: the lens-to-panel distance (tan-angle units); panotools: the warp scale
  // (OpenHMD: the largest lens-centre x offset on the panel, in mm).
  double radius_scale_mm = 1;
  std::array<double, 3> channel_scale{1, 1, 1};  // s_R, s_G, s_B
};

// From the profile's distortion spec ("none" gives the identity). radius_scale_mm:
//   polynomial: lens_to_panel_mm (r = panel mm / lens-to-panel, a tangent of the angle, docs/distortion.md);
//   panotools:  OpenHMD's warp scale, the larger of the two horizontal distances from the lens centre to the edges
//               of one eye's half panel: max(s/2, (w' - s)/2) for lens separation s and panel width w' (docs/stereo.md's
//               lens centre u = 1 - s/w' in the left half; the right eye is its mirror image).
//   none:       1 (the warp is the identity, so the unit does not matter).
// Throws vrg::InputError for an unknown model name or a panotools spec without exactly 4 coefficients.
LensWarp lens_warp(const DisplayProfile& p);

// g(r), r in the model's normalised units.
double warp_factor(const LensWarp& w, double r);
// s_c · r · g(r) (channel 0, 1, 2 = R, G, B); throws vrg::InputError for another channel.
double warped_radius(const LensWarp& w, double r, int channel);
// Where channel c of a panel point samples the rendered eye image, both in eye viewport pixels around the lens
// centre: centre + (p − centre)·s_c·g(|p − centre|·px_to_r), px_to_r converting pixels to the model's units. The
// distort pass evaluates this per pixel in its shader; its mesh method builds vertices from it.
glm::dvec2 warped_sample_px(const LensWarp& w, glm::dvec2 centre_px, double px_to_r, glm::dvec2 p_px, int channel);
// d(r·g(r))/dr, analytic.
double warp_slope(const LensWarp& w, double r);

// Inverse: r such that r·g(r) = r_s (green channel, s = 1), by Newton's method with a bisection fallback;
// |result·g(result) − r_s| <= tol. Where the warp folds, the root found is the one inside the first bracket
// [0, 2^n] with r·g(r) >= r_s. Throws vrg::InputError for r_s < 0 or when r·g(r) never reaches r_s.
double unwarp_radius(const LensWarp& w, double r_s, double tol = 1e-12);

// The fold check (docs/distortion.md): the warp must be monotonic, d(r g(r))/dr > 0, for every r in [0, r_max]. Returns the
// smallest radius where the slope is <= 0 (sampled at 4096 steps, then refined by bisection), or nullopt.
std::optional<double> fold_radius(const LensWarp& w, double r_max);

// Approximate inverse polynomial fitted by least squares (Cardboard's approach, docs/distortion.md) over [0, r_s_max]
// sampled densely, with the max abs radius error of the fit over that range.
//   polynomial: r = r_s·(1 + q1 r_s² + q2 r_s⁴ + ...)            (q0 = 1, power_step = 2: Cardboard's form)
//   panotools:  r = r_s·(1/d + q1 r_s + q2 r_s² + ...)           (q0 = 1/d, power_step = 1)
// Panotools has g(0) = d != 1 and odd powers of r, so the inverse starts with slope 1/d and has every power; forcing
// Cardboard's form on it would leave an error of (1/d − 1)·r_s near the centre (0.67 r_s for the DK1).
// none: q0 = 1 and no q: the identity.
struct InverseFit {
  std::vector<double> q;
  double max_error;
  double q0 = 1;
  int power_step = 2;
};
InverseFit fit_inverse(const LensWarp& w, double r_s_max, int terms = 4);
// Evaluates a fit: r_s·(q0 + Σ q_i r_s^(power_step·i)).
double fitted_inverse_radius(const InverseFit& f, double r_s);

// The largest normalised radius one eye's viewport reaches from its lens centre: the farthest corner of that eye's
// half panel from the lens centre (docs/stereo.md's lens_center_uv), in mm, divided by w.radius_scale_mm. This is the
// r_max to give fold_radius when validating a profile.
double max_eye_radius(const DisplayProfile& p, const LensWarp& w);

}  // namespace vrg::optics

namespace vrg::optics {

// The per-eye render resolution that keeps one rendered pixel per panel pixel at the lens centre after the warp
// (docs/distortion.md): near the centre a panel pixel spans s·g(0) sampled units, so a rendered pixel must be
// that small; the image must reach every point the eye's viewport samples, the farthest along each axis found on
// the viewport's border (the warp is monotonic in r). Green channel. Larger than the panel half for barrel warps.
vrg::Extent render_size_for_distortion(const DisplayProfile& p, const LensWarp& w, Eye eye);

// The same target with its placement: the rectangle [x0, x1] x [y0, y1] the warp samples, in panel pixels of the
// eye's viewport (origin at its top-left; a barrel warp reaches outside [0, w] x [0, h]), rendered at `size`. A
// raster pass renders the rectangle through the matching sub-frustum of the eye's; the distort pass maps a sample
// s (viewport pixels) to rendered pixel (s − (x0, y0))·size/(x1 − x0, y1 − y0).
struct DistortionTarget {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  vrg::Extent size;
};
DistortionTarget distortion_target(const DisplayProfile& p, const LensWarp& w, Eye eye);

}  // namespace vrg::optics
