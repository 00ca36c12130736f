// Lens distortion and chromatic aberration (docs/distortion.md).
#include "optics/distortion.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "optics/display.hpp"
#include "optics/stereo.hpp"

namespace vrg::optics {

namespace {

// Panotools (docs/distortion.md): g(r) = a r³ + b r² + c r + d, so r·g(r) = a r⁴ + b r³ + c r² + d r.
constexpr size_t kPanotoolsCoefficients = 4;

// docs/stereo.md: the lens centre in the left eye's half panel, in mm from its top-left corner (the right eye mirrors
// it, so its distances to the edges are the same). A desktop has no half panels: the mono eye on the full screen.
struct EyeViewport {
  double width_mm, height_mm, center_x_mm, center_y_mm;
};

EyeViewport eye_viewport(const DisplayProfile& p) {
  const bool headset = p.kind == DisplayKind::headset;
  const double w = headset ? p.width_mm / 2 : p.width_mm;
  const glm::dvec2 uv = lens_center_uv(p, headset ? Eye::left : Eye::mono);
  return {w, p.height_mm, uv.x * w, uv.y * p.height_mm};
}

// r·g(r) − r_s, the function unwarp_radius zeroes.
double residual(const LensWarp& w, double r, double r_s) { return r * warp_factor(w, r) - r_s; }

// Householder QR least squares: the x minimising |A x − b|, A given by columns (m rows, n columns, m >= n). QR
// rather than normal equations because the columns are powers of r_s up to r_s^9, whose Gram matrix is badly
// conditioned.
std::vector<double> least_squares(std::vector<std::vector<double>> a, std::vector<double> b) {
  const size_t n = a.size(), m = b.size();
  for (size_t j = 0; j < n; ++j) {
    double norm = 0;
    for (size_t i = j; i < m; ++i) norm += a[j][i] * a[j][i];
    norm = std::sqrt(norm);
    if (norm == 0) continue;
    const double alpha = a[j][j] > 0 ? -norm : norm;
    std::vector<double> v(a[j].begin() + j, a[j].end());
    v[0] -= alpha;
    double vv = 0;
    for (double x : v) vv += x * x;
    auto reflect = [&](std::vector<double>& col) {
      double dot = 0;
      for (size_t i = j; i < m; ++i) dot += v[i - j] * col[i];
      const double f = 2 * dot / vv;
      for (size_t i = j; i < m; ++i) col[i] -= f * v[i - j];
    };
    for (size_t c = j; c < n; ++c) reflect(a[c]);
    reflect(b);
  }
  std::vector<double> x(n, 0.0);
  for (size_t j = n; j-- > 0;) {
    double s = b[j];
    for (size_t c = j + 1; c < n; ++c) s -= a[c][j] * x[c];
    x[j] = a[j][j] != 0 ? s / a[j][j] : 0;
  }
  return x;
}

}  // namespace

LensWarp lens_warp(const DisplayProfile& p) {
  LensWarp w;
  const DistortionSpec& d = p.distortion;
  w.channel_scale = d.aberration;
  if (d.model == "none") return w;
  w.k = d.coefficients;
  if (d.model == "polynomial") {
    // Polynomial (docs/distortion.md): r in tan-angle units, panel mm over the lens-to-panel distance.
    w.model = DistortionModel::polynomial;
    w.radius_scale_mm = p.lens_to_panel_mm;
  } else if (d.model == "panotools") {
    if (w.k.size() != kPanotoolsCoefficients)
      throw InputError(p.path + ": panotools distortion takes 4 coefficients [a, b, c, d], got " +
                       std::to_string(w.k.size()));
    // docs/distortion.md: OpenHMD normalises r by the largest lens-centre x offset, i.e. the farther side edge of the half
    // panel: max(s/2, (w' − s)/2).
    w.model = DistortionModel::panotools;
    const EyeViewport v = eye_viewport(p);
    w.radius_scale_mm = std::max(v.center_x_mm, v.width_mm - v.center_x_mm);
  } else {
    throw InputError(p.path + ": unknown distortion model '" + d.model + "'; models: polynomial, panotools, none");
  }
  if (!(w.radius_scale_mm > 0))
    throw InputError(p.path + ": the distortion's radius scale is " + short_number(w.radius_scale_mm) +
                     " mm; it must be positive (lens_to_panel_mm for polynomial, the panel and lens separation for "
                     "panotools)");
  return w;
}

double warp_factor(const LensWarp& w, double r) {
  switch (w.model) {
    case DistortionModel::none: return 1;
    case DistortionModel::polynomial: {
      // docs/distortion.md: g(r) = 1 + k1 r² + k2 r⁴ + ..., by Horner in r².
      const double r2 = r * r;
      double g = 0;
      for (size_t i = w.k.size(); i-- > 0;) g = (g + w.k[i]) * r2;
      return 1 + g;
    }
    case DistortionModel::panotools: {
      // docs/distortion.md: g(r) = a r³ + b r² + c r + d, coefficients highest power first.
      double g = 0;
      for (double c : w.k) g = g * r + c;
      return g;
    }
  }
  return 1;
}

double warped_radius(const LensWarp& w, double r, int channel) {
  if (channel < 0 || channel > 2)
    throw InputError("warped_radius: channel " + std::to_string(channel) + " is not 0, 1 or 2 (R, G, B)");
  // docs/distortion.md: lateral chromatic aberration, r_c = s_c·r_s with r_s = r·g(r).
  return w.channel_scale[static_cast<size_t>(channel)] * r * warp_factor(w, r);
}

glm::dvec2 warped_sample_px(const LensWarp& w, glm::dvec2 centre_px, double px_to_r, glm::dvec2 p_px, int channel) {
  const glm::dvec2 d = p_px - centre_px;
  const double r = glm::length(d) * px_to_r;
  return r > 0 ? centre_px + d * (warped_radius(w, r, channel) / r) : centre_px;
}

double warp_slope(const LensWarp& w, double r) {
  switch (w.model) {
    case DistortionModel::none: return 1;
    case DistortionModel::polynomial: {
      // d/dr (r + k1 r³ + k2 r⁵ + ...) = 1 + 3 k1 r² + 5 k2 r⁴ + ... (the g of docs/distortion.md).
      const double r2 = r * r;
      double s = 0;
      for (size_t i = w.k.size(); i-- > 0;) s = (s + static_cast<double>(2 * i + 3) * w.k[i]) * r2;
      return 1 + s;
    }
    case DistortionModel::panotools: {
      // d/dr (a r⁴ + b r³ + c r² + d r) = 4a r³ + 3b r² + 2c r + d (the g of docs/distortion.md); k[j] multiplies r^(n−j).
      const size_t n = w.k.size();
      double s = 0;
      for (size_t j = 0; j < n; ++j) s = s * r + static_cast<double>(n - j) * w.k[j];
      return s;
    }
  }
  return 1;
}

double unwarp_radius(const LensWarp& w, double r_s, double tol) {
  if (!(r_s >= 0)) throw InputError("unwarp_radius: the warped radius " + short_number(r_s) + " is negative");
  // Bracket the root: r·g(r) is 0 at r = 0 and, for a lens that does not fold (docs/distortion.md), grows past r_s.
  double lo = 0, hi = std::max(1.0, r_s);
  for (int i = 0; residual(w, hi, r_s) < 0; ++i) {
    if (i == 64)
      throw InputError("unwarp_radius: r·g(r) never reaches " + std::to_string(r_s) + " (the warp folds)");
    lo = hi;
    hi *= 2;
  }
  // Newton from r_s/slope(0), the inverse's first-order term; a step leaving the bracket or a flat slope falls
  // back to bisection, which keeps the bracket valid even where the warp folds.
  const double s0 = warp_slope(w, 0);
  double r = s0 > 0 ? std::clamp(r_s / s0, lo, hi) : 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) {
    const double f = residual(w, r, r_s);
    if (std::abs(f) <= tol) return r;
    (f < 0 ? lo : hi) = r;
    const double slope = warp_slope(w, r);
    const double next = slope > 0 ? r - f / slope : lo - 1;
    r = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
    if (hi - lo <= 0) break;
  }
  // tol below the rounding of r·g(r): the bracket's best end.
  return std::abs(residual(w, lo, r_s)) < std::abs(residual(w, hi, r_s)) ? lo : hi;
}

std::optional<double> fold_radius(const LensWarp& w, double r_max) {
  // docs/distortion.md: coefficients that fold the image (slope <= 0) are an error. Sampling finds the first bad step; a
  // fold narrower than r_max/4096 between two samples could hide, which no shipped or plausible lens has.
  constexpr int kSteps = 4096;
  if (!(warp_slope(w, 0) > 0)) return 0.0;
  double good = 0;
  for (int i = 1; i <= kSteps; ++i) {
    const double r = r_max * i / kSteps;
    if (warp_slope(w, r) > 0) {
      good = r;
      continue;
    }
    double bad = r;
    while (bad - good > 1e-15 * std::max(1.0, bad)) {
      const double mid = 0.5 * (good + bad);
      if (mid <= good || mid >= bad) break;
      (warp_slope(w, mid) > 0 ? good : bad) = mid;
    }
    return bad;
  }
  return std::nullopt;
}

double fitted_inverse_radius(const InverseFit& f, double r_s) {
  const double step = std::pow(r_s, f.power_step);
  double s = 0;
  for (size_t i = f.q.size(); i-- > 0;) s = (s + f.q[i]) * step;
  return r_s * (f.q0 + s);
}

InverseFit fit_inverse(const LensWarp& w, double r_s_max, int terms) {
  InverseFit fit{{}, 0};
  if (w.model == DistortionModel::none) return fit;  // the identity is its own inverse
  if (!(r_s_max > 0) || terms < 1)
    throw InputError("fit_inverse: needs r_s_max > 0 and at least one term, got r_s_max " + short_number(r_s_max) +
                     ", terms " + std::to_string(terms));
  // docs/distortion.md: Cardboard fits r = r_s(1 + q1 r_s² + ...) by least squares. Panotools' inverse starts at slope 1/d
  // (d = g(0)) and has every power, so its form is r_s(1/d + q1 r_s + ...); see the header.
  if (w.model == DistortionModel::panotools) {
    fit.q0 = 1 / warp_slope(w, 0);
    fit.power_step = 1;
  }
  constexpr int kSamples = 2001;
  std::vector<double> exact(kSamples), rs(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    rs[i] = r_s_max * i / (kSamples - 1);
    exact[i] = unwarp_radius(w, rs[i]);
  }
  std::vector<std::vector<double>> a(static_cast<size_t>(terms), std::vector<double>(kSamples));
  std::vector<double> b(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    b[i] = exact[i] - fit.q0 * rs[i];
    const double step = std::pow(rs[i], fit.power_step);
    double col = rs[i];
    for (int t = 0; t < terms; ++t) a[t][i] = col *= step;
  }
  fit.q = least_squares(std::move(a), std::move(b));
  // The error on a grid 4x denser than the fit's, so it is not measured only where it was minimised.
  constexpr int kCheck = 4 * (kSamples - 1);
  for (int i = 0; i <= kCheck; ++i) {
    const double r_s = r_s_max * i / kCheck;
    fit.max_error = std::max(fit.max_error, std::abs(fitted_inverse_radius(fit, r_s) - unwarp_radius(w, r_s)));
  }
  return fit;
}

double max_eye_radius(const DisplayProfile& p, const LensWarp& w) {
  const EyeViewport v = eye_viewport(p);
  const double dx = std::max(v.center_x_mm, v.width_mm - v.center_x_mm);
  const double dy = std::max(v.center_y_mm, v.height_mm - v.center_y_mm);
  return std::hypot(dx, dy) / w.radius_scale_mm;
}

}  // namespace vrg::optics

namespace vrg::optics {

DistortionTarget distortion_target(const DisplayProfile& p, const LensWarp& w, Eye eye) {
  const Extent view = eye_resolution(p);
  const glm::dvec2 c = lens_center_uv(p, eye);
  const double cx = c.x * view.width, cy = c.y * view.height;
  const double delta = pixel_pitch_mm(p) / w.radius_scale_mm;  // one panel pixel in the model's units
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  auto visit = [&](double px, double py) {  // a panel point: where it samples, in the model's units
    const double dx = (px - cx) * delta, dy = (py - cy) * delta;
    const double k = warp_factor(w, std::hypot(dx, dy));
    x0 = std::min(x0, dx * k), x1 = std::max(x1, dx * k), y0 = std::min(y0, dy * k), y1 = std::max(y1, dy * k);
  };
  for (uint32_t i = 0; i <= view.width; ++i) visit(i, 0), visit(i, view.height);
  for (uint32_t j = 0; j <= view.height; ++j) visit(0, j), visit(view.width, j);
  const double texel = warp_factor(w, 0) * delta;  // a rendered pixel at the centre
  DistortionTarget t;
  t.size = {uint32_t(std::ceil((x1 - x0) / texel - 1e-9)), uint32_t(std::ceil((y1 - y0) / texel - 1e-9))};
  t.x0 = cx + x0 / delta, t.x1 = cx + x1 / delta, t.y0 = cy + y0 / delta, t.y1 = cy + y1 / delta;
  return t;
}

vrg::Extent render_size_for_distortion(const DisplayProfile& p, const LensWarp& w, Eye eye) {
  return distortion_target(p, w, eye).size;
}

}  // namespace vrg::optics
