// Foveated rendering plans: how many layers, where each ends, and at what resolution each renders (docs/optics.md
// and docs/foveation.md). Pure math, no Vulkan; the foveation pass renders, upsamples and blends what this plans.
//
// Rules:
// - Acuity (docs/foveation.md): MAR ω(e) = m·e + ω0 (degrees per cycle, e in degrees). The display resolves at best
//   ω* = display_mar_deg(pitch, distance) = 2·VA. A layer sampled s times more coarsely resolves s·ω*, invisible
//   beyond e(s) = (s·ω* − ω0)/m, clamped at 0. When s·ω* <= ω0 the layer is invisible everywhere: e = 0 whatever m.
//   Otherwise m <= 0 (acuity that does not fall off) gives +infinity, the limit m → 0+, without dividing by zero.
// - Guenter (docs/foveation.md): factors 1 = s_1 < s_2 < ... < s_n. Layer i < n covers e <= e(s_{i+1}) with a square around
//   the gaze point; the outermost layer covers the whole display at density 1/s_n. mar_deg = s_i·ω*, no blur.
// - Lecture 4's fixed split (docs/foveation.md), n layers: boundaries e_i = (i/n)·E, i = 1..n−1, where E is the eccentricity
//   of the display corner farthest from the gaze point (our choice for the lecture's "fov/2": it adapts to any gaze
//   and the outermost boundary always lies inside the display). Layer i spans [e_{i−1}, e_i] (e_0 = 0, e_n = ∞) and
//   must resolve the MAR at its inner edge: mar_deg = ω_i = ω(e_{i−1}) in degrees (the fovea: ω0). Its factor is
//   s_i = max(1, ω_i/ω*), except the fovea, s_1 = 1. blur_radius_px = d·tan(ω_i/2)/p, ω_i converted to radians:
//   half a cycle of the finest detail the layer must keep, in display pixels. Layers overlap (each inner square is
//   also inside the outer layers), so savings may fall below 1 when the factors clamp at 1.
// - Square half-size for an eccentricity e: exact r_px = d·tan(e)/p (eye on the screen normal through the gaze point,
//   docs/optics.md; e >= 90° gives ∞); small-angle r_px = e/VA (EE267). The square is [gaze − r, gaze + r] in x and y,
//   rounded outward to whole pixels (edges within 1e-9 px of an integer snap to it, so rounding noise adds no pixel),
//   then clipped to the display. A region less than one pixel across (r < 0.5 px) holds no pixel of detail and is
//   empty; so is a square clipped away by a gaze off the display. Sizes are never negative.
// - Only needed layers are kept: an empty layer is dropped; a layer whose clipped square covers the whole display
//   becomes the outermost (eccentricity_deg = ∞) and the layers outside it are dropped. The outermost kept layer
//   always covers the whole display. Hence m → 0 leaves one full-density layer (savings exactly 1) and a huge m
//   leaves only the outer layer (savings about s_n²).
// - render_px = ceil(size/s) per axis (a quotient within 1e-9, relative, above an integer counts as it), at least 1.
// - Factors for guenter: PlanOptions::sampling_factors if given and optimize is false; otherwise
//   optimal_sampling_factors (given factors are still validated). fixed_split derives its own factors and rejects
//   sampling_factors and optimize.
// - Invalid input throws vrg::InputError: layers outside 1..4, a factor count other than `layers`, s_1 != 1, a factor
//   below 1, non-increasing or non-finite factors, non-positive or non-finite pitch or distance, an empty display,
//   a non-finite gaze or acuity parameter.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "optics/profile.hpp"

namespace vrg::optics {

struct AcuityModel {
  double m = 0.0275;         // MAR slope, degrees per cycle per degree of eccentricity (EE267; Guenter 0.022..0.0275)
  double w0_deg = 1.0 / 48;  // MAR at the fovea, degrees per cycle
};

double mar_deg(const AcuityModel& a, double eccentricity_deg);  // ω(e) = m·e + ω0
// e(s) = (s·ω* − ω0)/m, clamped at 0; see the rules above for m <= 0.
double layer_eccentricity_deg(const AcuityModel& a, double display_mar_deg, double sampling_factor);

// Where the viewer looks and how the display is seen. Desktop: its pixel pitch and viewer distance; headset: the
// magnified pixel (pixel_view) per eye, over one eye's resolution (eye_resolution).
struct FoveationGeometry {
  Extent display_px;            // the image being foveated (one eye)
  double pixel_pitch_mm = 0;    // as seen (magnified for a headset)
  double viewer_distance_mm = 0;  // eye to the (virtual) screen
  double gaze_x_px = 0, gaze_y_px = 0;  // anywhere, also off the display; x right, y down, (0,0) = top-left corner
  bool exact_eccentricity = true;  // false: the small-angle form e ≈ r_px·VA (EE267), for comparison
};
FoveationGeometry foveation_geometry(const DisplayProfile& p, double gaze_x_px, double gaze_y_px);

// Half-size in display pixels of the square that holds every point within `eccentricity_deg` of the gaze point
// (before rounding and clipping); +infinity when the eccentricity reaches 90° (exact) or is infinite.
double square_half_size_px(const FoveationGeometry& g, double eccentricity_deg);

enum class LayerScheme { guenter, fixed_split };
std::string layer_scheme_name(LayerScheme s);  // "guenter" | "fixed_split"

struct PlanOptions {
  LayerScheme scheme = LayerScheme::guenter;
  int layers = 3;                        // 1..4
  std::vector<double> sampling_factors;  // guenter: s_1 = 1 < s_2 < ... (size = layers); empty = optimise
  bool optimize = false;                 // guenter: choose s_2.. that minimise the rendered pixel count
};

struct LayerPlan {
  double sampling_factor = 1;          // s_i: the layer renders at 1/s_i of the display's linear resolution
  double eccentricity_deg = 0;         // the layer's outer bound e_i (+inf for the outermost layer)
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // its square in display pixels after clipping: [x0, x1) x [y0, y1)
  Extent render_px{};                  // ceil((x1-x0)/s), ceil((y1-y0)/s)
  double mar_deg = 0;                  // the MAR this layer must resolve: guenter s_i·ω*, fixed_split ω(e_{i−1})
  double blur_radius_px = 0;           // fixed_split: d·tan(ω_i/2)/p (lecture 4, docs/foveation.md); 0 for guenter
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct FoveationPlan {
  std::vector<LayerPlan> layers;  // inner first, outermost last; only the layers that are needed
  uint64_t display_pixels = 0;
  uint64_t rendered_pixels = 0;  // Σ render_px over the layers
  double savings = 1;            // display_pixels / rendered_pixels (docs/foveation.md, "pixel savings")
  double display_mar_deg = 0;    // ω* = 2·VA
};

FoveationPlan plan_foveation(const FoveationGeometry& g, const AcuityModel& a, const PlanOptions& o);

// The texels of layer `coarse` that no reader needs because the finer layer covers them at full weight
// (docs/foveation.md, "Hidden texels"): [x0, x1) x [y0, y1) in the coarse layer's render pixels, empty when there
// are none. A reader takes a display position p from the coarse layer by bilinear filtering at
// t = (p - x0)·render/extent - 1/2 (the texels floor(t) and floor(t) + 1), and from the finer layer at weight 1
// wherever p lies blend_px or more inside every edge of the finer square. A texel is hidden when every position
// that filters it lies there, with one texel of margin on each side; edges on the image's border are treated like
// the others, which only gives up a few texels.
struct TexelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const TexelRect&) const = default;
};
TexelRect hidden_texels(const LayerPlan& coarse, const LayerPlan& finer, double blend_px);

// A live gaze (docs/live.md): the plan `rest` with the gaze moved to (g.gaze_x_px, g.gaze_y_px). The same layers
// (factors, bounds, count): each inner square is recomputed around the new gaze by the rules above (rounded
// outward, clipped), so at the rest gaze it is `rest` exactly; an inner layer whose square leaves the display is
// empty (render_px 0, skipped). The outermost layer keeps covering the display. Sizes, savings recomputed.
FoveationPlan move_gaze(const FoveationPlan& rest, const FoveationGeometry& g);
// The largest render size layer `l` takes at any gaze, for allocating it once: its square unclipped is at most
// ceil(2r) + 1 pixels across after rounding outward (r = square_half_size_px), capped by the display.
Extent max_render_px(const FoveationGeometry& g, const LayerPlan& l);

// Guenter factors 1 = s_1 < s_2 < ... < s_n (n = layers, 1..4) that minimise rendered_pixels: the exact minimum over
// the grid s ∈ {1, 1.01, ..., 16}, ties going to the smaller factors; deterministic. See foveation_optimize.cpp.
std::vector<double> optimal_sampling_factors(const FoveationGeometry& g, const AcuityModel& a, int layers);

namespace detail {
// Shared by the planner and the optimiser so both count exactly the same pixels.
struct PixelSquare {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool covers(Extent d) const { return x0 == 0 && y0 == 0 && x1 == int(d.width) && y1 == int(d.height); }
};
PixelSquare layer_square(const FoveationGeometry& g, double eccentricity_deg);  // rounded outward, clipped
// ceil(size/s), at least 1 for a non-empty span; a quotient within 1e-9 (relative) above an integer counts as it.
// Inline: the optimiser calls it millions of times.
inline uint32_t render_size(int size_px, double sampling_factor) {
  if (size_px <= 0) return 0;
  const double q = double(size_px) / sampling_factor;
  const double n = std::ceil(q - 1e-9 * (q > 1 ? q : 1.0));
  return n < 1 ? 1u : uint32_t(n);
}
void validate_geometry(const FoveationGeometry& g, const AcuityModel& a);
}  // namespace detail

}  // namespace vrg::optics
