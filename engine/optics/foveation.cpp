#include "optics/foveation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "optics/display.hpp"

namespace vrg::optics {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double snap_px = 1e-9;  // below any real geometry, above the rounding noise of d·tan(e)/p

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

[[noreturn]] void fail(const std::string& what) { throw InputError("foveation: " + what); }

// Pixel edges are integers: snap values that missed one by rounding noise, then round outward.
double snapped(double v) {
  const double r = std::round(v);
  return std::abs(v - r) < snap_px ? r : v;
}

// One span [gaze − r, gaze + r] rounded outward, clipped to [0, size]; clamped as doubles so ∞ never reaches an int.
void clipped_span(double gaze, double r, uint32_t size, int& lo, int& hi) {
  const double a = std::clamp(std::floor(snapped(gaze - r)), 0.0, double(size));
  const double b = std::clamp(std::ceil(snapped(gaze + r)), 0.0, double(size));
  lo = int(a);
  hi = std::max(lo, int(b));
}

// What a layer is, before its square is clipped and the unneeded layers dropped.
struct LayerSpec {
  double s;        // sampling factor
  double e_outer;  // outer bound, degrees (∞ for the last)
  double mar;      // degrees per cycle
  double blur_px;
};

void validate_options(const PlanOptions& o) {
  if (o.layers < 1 || o.layers > 4) fail("layers must be 1 to 4, got " + std::to_string(o.layers));
  const auto& f = o.sampling_factors;
  if (o.scheme == LayerScheme::fixed_split) {
    if (!f.empty() || o.optimize)
      fail("sampling_factors and optimize apply to the guenter scheme only; fixed_split derives its factors");
    return;
  }
  if (f.empty()) return;
  if (f.size() != size_t(o.layers))
    fail("expected " + std::to_string(o.layers) + " sampling factors (one per layer), got " +
         std::to_string(f.size()));
  for (size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f[i])) fail("sampling factor " + std::to_string(i + 1) + " is not finite");
    if (f[i] < 1) fail("sampling factor " + std::to_string(i + 1) + " is " + short_number(f[i]) + ", below 1");
    if (i > 0 && f[i] <= f[i - 1])
      fail("sampling factors must increase: s_" + std::to_string(i + 1) + " = " + short_number(f[i]) + " after s_" +
           std::to_string(i) + " = " + short_number(f[i - 1]));
  }
  if (f[0] != 1) fail("the first sampling factor (the fovea) must be 1, got " + short_number(f[0]));
}

// Guenter (docs/foveation.md): layer i < n ends where the next layer becomes invisible, e(s_{i+1}).
std::vector<LayerSpec> guenter_layers(const std::vector<double>& s, const AcuityModel& a, double w_star) {
  std::vector<LayerSpec> out;
  for (size_t i = 0; i < s.size(); ++i) {
    const double e = i + 1 < s.size() ? layer_eccentricity_deg(a, w_star, s[i + 1]) : infinity;
    out.push_back({s[i], e, s[i] * w_star, 0.0});
  }
  return out;
}

// Eccentricity of the display corner farthest from the gaze point (the fixed split's E).
double farthest_corner_deg(const FoveationGeometry& g) {
  const double dx = std::max(std::abs(g.gaze_x_px), std::abs(double(g.display_px.width) - g.gaze_x_px));
  const double dy = std::max(std::abs(g.gaze_y_px), std::abs(double(g.display_px.height) - g.gaze_y_px));
  const double r_px = std::hypot(dx, dy);
  if (!g.exact_eccentricity) return r_px * pixel_visual_angle_deg(g.pixel_pitch_mm, g.viewer_distance_mm);
  return eccentricity_deg(r_px * g.pixel_pitch_mm, 0.0, g.viewer_distance_mm);  // docs/optics.md, exact
}

// Lecture 4 (docs/foveation.md): e_i = (i/n)·E; a layer resolves ω at its inner edge; blur = d·tan(ω/2)/p.
std::vector<LayerSpec> fixed_split_layers(const FoveationGeometry& g, const AcuityModel& a, int n, double w_star) {
  const double big_e = farthest_corner_deg(g);
  std::vector<LayerSpec> out;
  for (int i = 1; i <= n; ++i) {
    const double inner = double(i - 1) / n * big_e;
    const double outer = i < n ? double(i) / n * big_e : infinity;
    const double w = mar_deg(a, inner);
    const double s = i == 1 ? 1.0 : std::max(1.0, w / w_star);
    const double blur = g.viewer_distance_mm * std::tan(radians(w) / 2.0) / g.pixel_pitch_mm;
    out.push_back({s, outer, w, blur});
  }
  return out;
}

// Clips each layer's square and keeps only the needed layers (rules in the header).
void assemble(const FoveationGeometry& g, const std::vector<LayerSpec>& specs, FoveationPlan& plan) {
  const Extent d = g.display_px;
  for (size_t i = 0; i < specs.size(); ++i) {
    const LayerSpec& spec = specs[i];
    detail::PixelSquare sq{0, 0, int(d.width), int(d.height)};
    const bool last = i + 1 == specs.size();
    if (!last) sq = detail::layer_square(g, spec.e_outer);
    if (!last && sq.empty()) continue;
    const bool outermost = last || sq.covers(d);
    LayerPlan l;
    l.sampling_factor = spec.s;
    l.eccentricity_deg = outermost ? infinity : spec.e_outer;
    l.x0 = sq.x0, l.y0 = sq.y0, l.x1 = sq.x1, l.y1 = sq.y1;
    l.render_px = {detail::render_size(sq.x1 - sq.x0, spec.s), detail::render_size(sq.y1 - sq.y0, spec.s)};
    l.mar_deg = spec.mar;
    l.blur_radius_px = spec.blur_px;
    plan.rendered_pixels += l.render_px.pixels();
    plan.layers.push_back(l);
    if (outermost) break;
  }
}

}  // namespace

double mar_deg(const AcuityModel& a, double eccentricity_deg) {
  return a.m * eccentricity_deg + a.w0_deg;  // docs/foveation.md: ω(e) = m·e + ω0
}

double layer_eccentricity_deg(const AcuityModel& a, double display_mar_deg, double sampling_factor) {
  // docs/foveation.md: e(s) = (s·ω* − ω0)/m, clamped at 0. A layer finer than the foveal MAR is invisible everywhere (0);
  // with no fall-off (m <= 0) a coarser one is visible everywhere (∞), the m → 0+ limit.
  const double excess = sampling_factor * display_mar_deg - a.w0_deg;
  if (!(excess > 0)) return 0.0;
  if (a.m <= 0) return infinity;
  return excess / a.m;
}

FoveationGeometry foveation_geometry(const DisplayProfile& p, double gaze_x_px, double gaze_y_px) {
  const PixelView v = pixel_view(p);  // the magnified pixel for a headset (docs/stereo.md)
  FoveationGeometry g;
  g.display_px = eye_resolution(p);
  g.pixel_pitch_mm = v.pitch_mm;
  g.viewer_distance_mm = v.distance_mm;
  g.gaze_x_px = gaze_x_px;
  g.gaze_y_px = gaze_y_px;
  return g;
}

double square_half_size_px(const FoveationGeometry& g, double eccentricity_deg) {
  if (!(eccentricity_deg > 0)) return 0.0;
  if (!g.exact_eccentricity)  // EE267's small-angle form: e ≈ r_px·VA
    return eccentricity_deg / pixel_visual_angle_deg(g.pixel_pitch_mm, g.viewer_distance_mm);
  if (eccentricity_deg >= 90.0) return infinity;  // beyond the screen plane: every point qualifies
  // docs/optics.md, inverted: e = atan(r·p/d) for the eye on the normal through the gaze point, so r = d·tan(e)/p.
  return g.viewer_distance_mm * std::tan(radians(eccentricity_deg)) / g.pixel_pitch_mm;
}

std::string layer_scheme_name(LayerScheme s) { return s == LayerScheme::guenter ? "guenter" : "fixed_split"; }

namespace detail {

PixelSquare layer_square(const FoveationGeometry& g, double eccentricity_deg) {
  const double r = square_half_size_px(g, eccentricity_deg);
  PixelSquare sq;
  if (r < 0.5) return sq;  // narrower than one pixel: no pixel of detail to keep
  clipped_span(g.gaze_x_px, r, g.display_px.width, sq.x0, sq.x1);
  clipped_span(g.gaze_y_px, r, g.display_px.height, sq.y0, sq.y1);
  return sq;
}

void validate_geometry(const FoveationGeometry& g, const AcuityModel& a) {
  if (!(g.pixel_pitch_mm > 0) || !std::isfinite(g.pixel_pitch_mm))
    fail("pixel pitch must be positive and finite, got " + short_number(g.pixel_pitch_mm) + " mm");
  if (!(g.viewer_distance_mm > 0) || !std::isfinite(g.viewer_distance_mm))
    fail("viewer distance must be positive and finite, got " + short_number(g.viewer_distance_mm) + " mm");
  if (g.display_px.width == 0 || g.display_px.height == 0)
    fail("the display has no pixels (" + extent_string(g.display_px) + ")");
  if (!std::isfinite(g.gaze_x_px) || !std::isfinite(g.gaze_y_px)) fail("the gaze point is not finite");
  if (!std::isfinite(a.m) || !std::isfinite(a.w0_deg)) fail("the acuity model (m, w0) is not finite");
}

}  // namespace detail

FoveationPlan plan_foveation(const FoveationGeometry& g, const AcuityModel& a, const PlanOptions& o) {
  detail::validate_geometry(g, a);
  validate_options(o);
  FoveationPlan plan;
  plan.display_mar_deg = display_mar_deg(g.pixel_pitch_mm, g.viewer_distance_mm);  // ω* = 2·VA (docs/foveation.md)
  plan.display_pixels = g.display_px.pixels();
  std::vector<LayerSpec> specs;
  if (o.scheme == LayerScheme::fixed_split) {
    specs = fixed_split_layers(g, a, o.layers, plan.display_mar_deg);
  } else {
    const bool optimise = o.optimize || o.sampling_factors.empty();
    const auto s = optimise ? optimal_sampling_factors(g, a, o.layers) : o.sampling_factors;
    specs = guenter_layers(s, a, plan.display_mar_deg);
  }
  assemble(g, specs, plan);
  plan.savings = double(plan.display_pixels) / double(plan.rendered_pixels);  // docs/foveation.md; the outer layer has >= 1
  return plan;
}

TexelRect hidden_texels(const LayerPlan& coarse, const LayerPlan& finer, double blend_px) {
  if (coarse.empty() || finer.empty()) return {};
  // One axis: the coarse texels k whose filter support (k - 1/2, k + 3/2)/scale + c0, in display pixels, lies
  // within [f0 + blend, f1 - blend], shrunk by one texel on each side.
  auto axis = [&](int c0, int c1, unsigned render, int f0, int f1, int& lo, int& hi) {
    const double scale = double(render) / double(c1 - c0);
    lo = int(std::ceil((f0 + blend_px - c0) * scale + 0.5)) + 1;
    hi = int(std::floor((f1 - blend_px - c0) * scale - 1.5));  // the last hidden texel is hi - 1 (margin taken)
    lo = std::max(lo, 0);
    hi = std::min(hi, int(render));
  };
  TexelRect r;
  axis(coarse.x0, coarse.x1, coarse.render_px.width, finer.x0, finer.x1, r.x0, r.x1);
  axis(coarse.y0, coarse.y1, coarse.render_px.height, finer.y0, finer.y1, r.y0, r.y1);
  return r.empty() ? TexelRect{} : r;
}

}  // namespace vrg::optics
