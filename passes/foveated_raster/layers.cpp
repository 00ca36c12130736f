#include "passes/foveated_raster/layers.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/diagnostics.hpp"

namespace vrg::passes {

using namespace graph;

std::vector<ParamSpec> foveation_params() {
  const optics::AcuityModel defaults;
  return {
      {"m", ParamType::number, "deg/deg", 0, 1e9, ParamValue{defaults.m}, "",
       "acuity slope: MAR grows by m degrees per cycle per degree of eccentricity (EE267 0.0275)"},
      {"w0", ParamType::number, "deg", 0, 1, ParamValue{defaults.w0_deg}, "", "MAR at the fovea, degrees per cycle"},
      {"gaze", ParamType::vec2, "px", -1e6, 1e6, std::nullopt, "the image centre",
       "gaze point in the eye's image, pixels from its top-left corner; may lie off the image"},
      {"layers", ParamType::integer, "", 1, 4, ParamValue{3LL}, "", "layer count, the fovea included"},
      {"scheme", ParamType::choice, "", 0, 0, ParamValue{std::string("guenter")}, "",
       "guenter (acuity-derived bounds for the sampling factors) or fixed_split (lecture 4)",
       {"guenter", "fixed_split"}},
      {"s2", ParamType::number, "", 1, 16, std::nullopt, "optimised", "guenter: sampling factor of layer 2"},
      {"s3", ParamType::number, "", 1, 16, std::nullopt, "optimised", "guenter: sampling factor of layer 3"},
      {"s4", ParamType::number, "", 1, 16, std::nullopt, "optimised", "guenter: sampling factor of layer 4"},
  };
}

std::vector<graph::ParamSpec> composite_params() {
  return {{"blend_px", ParamType::number, "px", 0, 1024, ParamValue{16.0}, "",
           "width of the blend band inside each inner layer's boundary"},
          {"upsample", ParamType::choice, "", 0, 0, ParamValue{std::string("blocked")}, "",
           "how the composite upsamples a coarse layer where it blends nothing: blocked (rows of 8 pixels from a "
           "window of texels) or general (the blending kernel at every pixel: the same values, slower)",
           {"blocked", "general"}}};
}

optics::FoveationGeometry foveated_geometry(const ParamSet& p, const optics::DisplayProfile& profile, Extent display) {
  const double gx = p.has("gaze") ? p.vec2("gaze")[0] : display.width / 2.0;
  const double gy = p.has("gaze") ? p.vec2("gaze")[1] : display.height / 2.0;
  optics::FoveationGeometry g = optics::foveation_geometry(profile, gx, gy);
  g.display_px = display;
  return g;
}

optics::FoveationPlan frame_layers(const optics::FoveationPlan& rest, const optics::FoveationGeometry& g,
                                   const graph::FrameInputs& inputs, int eye) {
  const auto& gaze = inputs.gaze[size_t(eye)];
  if (!gaze) return rest;
  optics::FoveationGeometry moved = g;
  moved.gaze_x_px = gaze->x * g.display_px.width, moved.gaze_y_px = gaze->y * g.display_px.height;
  return optics::move_gaze(rest, moved);
}

bool fovea_full_size(const optics::FoveationPlan& plan, size_t i) {
  return i == 0 && i + 1 < plan.layers.size() && plan.layers[0].sampling_factor == 1.0;
}

Extent layer_allocation(const optics::FoveationGeometry& g, const optics::FoveationPlan& plan, size_t i) {
  if (fovea_full_size(plan, i)) return g.display_px;
  if (i + 1 == plan.layers.size()) return plan.layers[i].render_px;
  return optics::max_render_px(g, plan.layers[i]);
}

optics::FoveationPlan foveated_layers(const ParamSet& p, const optics::DisplayProfile& profile, Extent display) {
  const optics::FoveationGeometry g = foveated_geometry(p, profile, display);
  const optics::AcuityModel a{p.number("m"), p.number("w0")};
  optics::PlanOptions o;
  o.layers = int(p.integer("layers"));
  o.scheme = p.choice("scheme") == "fixed_split" ? optics::LayerScheme::fixed_split : optics::LayerScheme::guenter;
  const char* names[] = {"s2", "s3", "s4"};
  int given = 0;
  for (int i = 0; i < o.layers - 1; ++i) given += p.has(names[i]);
  if (given > 0 && o.scheme == optics::LayerScheme::guenter) {
    if (given != o.layers - 1)
      throw InputError("give all of s2.." + std::string(names[o.layers - 2]) + " or none (optimised)");
    o.sampling_factors.push_back(1.0);
    for (int i = 0; i < o.layers - 1; ++i) o.sampling_factors.push_back(p.number(names[i]));
  }
  return optics::plan_foveation(g, a, o);
}

std::optional<optics::FoveationPlan> plan_if_valid(const ShapeQuery& q, Extent display) {
  if (!q.profile) return std::nullopt;
  try {
    return foveated_layers(q.params, *q.profile, display);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

std::vector<std::string> plan_errors(const ShapeQuery& q, Extent display, const std::string& pass_type) {
  if (q.lacks_profile()) return {"a " + pass_type + " pass needs a display profile ('display:')"};
  if (!q.profile) return {};  // it failed to load, and said why
  try {
    foveated_layers(q.params, *q.profile, display);
  } catch (const InputError& e) {
    return {e.what()};
  }
  return {};
}

void add_composite_steps(std::vector<StepSpec>& steps, size_t layers, const std::function<std::string(size_t)>& image,
                         const std::function<StepRecordFn(size_t)>& record, const std::string& target,
                         const std::string& label, const StepRecordFn& copy) {
  for (size_t c = 0; c < layers; ++c) {
    const size_t i = layers - 1 - c;
    steps.push_back({composite_step(i, label),
                     {{image(i), Use::storage_read}, {target, c == 0 ? Use::storage_write : Use::storage_read_write}},
                     false,
                     record(c)});
    steps.back().composites = target;
    if (c == 0)
      steps.back().floor_bytes = [outer = image(i), target](const FloorQuery& q) {
        return double(q.bytes(target) + q.bytes(outer));
      };
  }
  if (copy && layers > 0) {
    steps.push_back({composite_copy_step(label), {{image(0), Use::transfer_read}, {target, Use::transfer_write}}, false,
                     copy});
    steps.back().composites = target;
  }
}

bool composites_by_copy(bool fovea_full_size, Format fovea, Format target) { return fovea_full_size && fovea == target; }

UpsampleRow upsample_row(double sampling_factor, int extent_min, int extent_max) {
  if (extent_min < 1 || extent_min > extent_max) throw std::logic_error("upsample_row: no square widths");
  // The texels per pixel as the shader divides them, float(ceil(e/s)) / float(e), over the squares' widths.
  float lo = INFINITY, hi = 0;
  for (int e = extent_min; e <= extent_max; ++e) {
    const float t = float(optics::detail::render_size(e, sampling_factor)) / float(e);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  // The last pixel's left texel lies at most floor(7·hi + 0.01) + 1 past the first (shaders/upsample_row.glsl), and
  // its right one next to it; 0.02 here covers the shader's float32 evaluation of that bound.
  return {int(std::floor(7 * double(hi) + 0.02)) + 3, lo, hi};
}

UpsampleRow layer_upsample_row(const optics::FoveationPlan& plan, size_t i, int width, int inner_min) {
  const double s = plan.layers.at(i).sampling_factor;
  return i + 1 == plan.layers.size() ? upsample_row(s, width, width) : upsample_row(s, inner_min, width);
}

std::string layer_draw_step(size_t i) { return "layer" + std::to_string(i); }
std::string layer_shading_step(size_t i) { return layer_draw_step(i) + " shading"; }
std::string composite_step(size_t i, const std::string& label) { return label + " layer" + std::to_string(i); }
std::string composite_copy_step(const std::string& label) { return composite_step(0, label) + " copy"; }

}  // namespace vrg::passes
