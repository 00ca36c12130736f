#include "measure.hpp"

#include <algorithm>
#include <cmath>

#include "core/stats.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "passes/builtin.hpp"
#include "passes/foveated_raster/layers.hpp"

namespace vrg::fovea {
namespace {

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string graph_text(const Options& o, double m, bool foveated) {
  std::string g = "vrgraph: 1\ndisplay: " + o.display + "\nscene: {preset: ee267, tessellation: auto}\npasses:\n";
  if (!foveated) return g + "  - {name: full, type: raster, out: {color: image}}\noutputs: [image]\n";
  g += "  - {name: fov, type: foveated_raster, out: {dst: image}, params: {m: " + number(m) +
       ", layers: " + std::to_string(o.layers) + ", scheme: " + o.scheme;
  if (o.gaze) g += ", gaze: [" + number(o.gaze->first) + ", " + number(o.gaze->second) + "]";
  return g + "}}\noutputs: [image]\n";
}

// --set entries for a pass the graph lacks are left out (fov.* for the full-resolution graph).
std::vector<std::string> sets_for(const Options& o, bool foveated) {
  std::vector<std::string> out;
  for (const std::string& s : o.sets)
    if (foveated || s.rfind("fov.", 0) != 0) out.push_back(s);
  return out;
}

graph::Plan compile(const Options& o, double m, bool foveated) {
  Diagnostics d;
  auto plan = graph::compile_graph_text(graph_text(o, m, foveated), foveated ? "<foveated graph>" : "<full graph>",
                                        sets_for(o, foveated), passes::builtin_registry(), d);
  if (!plan) throw InputError(d);
  return std::move(*plan);
}

}  // namespace

optics::FoveationPlan plan_for(const Options& o, double m) {
  const graph::Plan p = compile(o, m, true);
  // The same function the pass plans with, on the same parameters, profile and image size.
  const graph::PlannedPass& pass = p.passes.at(0);
  return passes::foveated_layers(pass.params, *p.display_profile, p.resources[size_t(pass.outputs.at("dst"))].size);
}

Measurement measure(gpu::Context& ctx, const Options& o, double m, const optics::FoveationPlan& plan) {
  const graph::Plan full_plan = compile(o, m, false), fov_plan = compile(o, m, true);
  graph::Executor full(ctx, full_plan), fov(ctx, fov_plan);
  full.upload_inputs({});
  fov.upload_inputs({});
  std::vector<double> full_ms, fov_ms, composite_ms;
  std::vector<std::vector<double>> layer_ms(plan.layers.size());
  const graph::PlannedPass& fp = fov_plan.passes.at(0);
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    const graph::FrameTiming a = full.run_frame();
    const graph::FrameTiming b = fov.run_frame();
    if (f < o.warmup) continue;
    full_ms.push_back(a.pass_ms[0]);
    fov_ms.push_back(b.pass_ms[0]);
    double composite = 0;
    for (int k = 0; k < fp.step_count; ++k) {
      const size_t st = size_t(fp.first_step + k);
      if (fov_plan.steps[st].raster) layer_ms[size_t(k)].push_back(b.step_ms[st]);
      else composite += b.step_ms[st];
    }
    composite_ms.push_back(composite);
  }
  Measurement r;
  r.full_ms = summarize(full_ms).median;
  r.foveated_ms = summarize(fov_ms).median;
  r.composite_ms = summarize(composite_ms).median;
  for (const auto& l : layer_ms) r.layer_ms.push_back(summarize(l).median);

  const io::ImageF a = full.read_output("image"), b = fov.read_output("image");
  const optics::LayerPlan& fovea = plan.layers.front();
  const int band = plan.layers.size() > 1 ? int(std::ceil(fp.params.number("blend_px"))) + 1 : 0;
  double sq = 0, abs_sum = 0;
  size_t n = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) {
      const bool in_fovea = int(x) >= fovea.x0 && int(x) < fovea.x1 && int(y) >= fovea.y0 && int(y) < fovea.y1;
      const bool in_core = int(x) >= fovea.x0 + band && int(x) < fovea.x1 - band && int(y) >= fovea.y0 + band &&
                           int(y) < fovea.y1 - band;
      for (int c = 0; c < 3; ++c) {
        const double va = std::clamp(double(a.at(x, y, c)), 0.0, 1.0), vb = std::clamp(double(b.at(x, y, c)), 0.0, 1.0);
        const double e = std::fabs(va - vb);
        if (in_core) r.fovea_max_abs = std::max(r.fovea_max_abs, e);
        if (!in_fovea) {
          sq += e * e;
          abs_sum += e;
          ++n;
        }
      }
    }
  r.periphery_mean_abs = n ? abs_sum / double(n) : std::nan("");
  r.periphery_psnr_db = n ? (sq > 0 ? 10 * std::log10(double(n) / sq) : INFINITY) : std::nan("");
  return r;
}

}  // namespace vrg::fovea
