#include "measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "copy_reference.hpp"
#include "core/stats.hpp"
#include "core/text.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "graph/frame_source.hpp"
#include "io/image_error.hpp"
#include "passes/builtin.hpp"
#include "passes/foveated_raster/layers.hpp"

namespace vrg::fovea {
namespace {

std::string number(double v) { return short_number(v, 9); }

enum class Kind { full, layered, post };

// With a display step the render goes to `eye` and the step writes `image` (rgba16f, so the comparison keeps the
// render's precision); the foveated render's step reads its layers.
std::string graph_text(const Options& o, double m, Kind kind) {
  std::string g = "vrgraph: 1\ndisplay: " + o.display + "\nscene: {preset: ee267, tessellation: auto}\n";
  const bool shown = o.display_step && kind != Kind::post;
  const std::string render = shown ? "eye" : "image";
  if (shown) g += "resources: {image: {format: rgba16f}}\n";
  g += "passes:\n";
  const std::string tail =
      (shown ? "  - {name: show, type: convert, in: {src: eye}, out: {dst: image}}\n" : "") + std::string("outputs: [image]\n");
  if (kind == Kind::full) return g + "  - {name: full, type: raster, out: {color: " + render + "}}\n" + tail;
  std::string params = "m: " + number(m) + ", layers: " + std::to_string(o.layers) + ", scheme: " + o.scheme;
  if (o.gaze) params += ", gaze: [" + number(o.gaze->first) + ", " + number(o.gaze->second) + "]";
  if (kind == Kind::layered)
    return g + "  - {name: fov, type: foveated_raster, out: {dst: " + render + "}, params: {" + params + "}}\n" + tail;
  return g + "  - {name: full, type: raster, out: {color: full}}\n"
             "  - {name: post, type: foveate, in: {src: full}, out: {dst: image}, params: {" + params +
             "}}\noutputs: [image, full]\n";
}

// --set entries for a pass the graph lacks are left out (fov.* and post.* go to their own graphs, show.* to the
// two with a display step).
std::vector<std::string> sets_for(const Options& o, Kind kind) {
  std::vector<std::string> out;
  for (const std::string& s : o.sets) {
    const bool fov = s.rfind("fov.", 0) == 0, post = s.rfind("post.", 0) == 0, show = s.rfind("show.", 0) == 0;
    if ((!fov && !post && !show) || (fov && kind == Kind::layered) || (post && kind == Kind::post) ||
        (show && kind != Kind::post))
      out.push_back(s);
  }
  return out;
}

// every_frame: the outputs read back at the end of every frame (a moving gaze compares each frame).
graph::Plan compile(const Options& o, double m, Kind kind, bool every_frame = false) {
  Diagnostics d;
  const char* names[] = {"<full graph>", "<foveated graph>", "<post-process graph>"};
  auto plan = graph::compile_graph_text(graph_text(o, m, kind), names[int(kind)], sets_for(o, kind),
                                        passes::builtin_registry(), d, {},
                                        [every_frame](graph::CompileOptions& c) { c.readback_every_frame = every_frame; });
  if (!plan) throw InputError(d);
  return std::move(*plan);
}

struct ImageError {
  double fovea_max_abs = 0, psnr_db = 0, mean_abs = 0;
};

// Against the full-resolution image (io::image_error): max abs inside the fovea outside its blend band (NaN when
// nothing is left there), PSNR and mean abs outside the fovea.
ImageError compare(const io::ImageF& a, const io::ImageF& b, const optics::FoveationPlan& plan, double blend_px) {
  const optics::LayerPlan& fovea = plan.layers.front();
  const int band = plan.layers.size() > 1 ? int(std::ceil(blend_px)) + 1 : 0;
  auto in_fovea = [&](uint32_t x, uint32_t y) {
    return int(x) >= fovea.x0 && int(x) < fovea.x1 && int(y) >= fovea.y0 && int(y) < fovea.y1;
  };
  auto in_core = [&](uint32_t x, uint32_t y) {
    return int(x) >= fovea.x0 + band && int(x) < fovea.x1 - band && int(y) >= fovea.y0 + band && int(y) < fovea.y1 - band;
  };
  const io::ImageError periphery = io::image_error(a, b, [&](uint32_t x, uint32_t y) { return !in_fovea(x, y); });
  // NaN where the fovea is no wider than its bands: no pixel to compare is not a fovea found identical.
  const io::ImageError core = io::image_error(a, b, in_core);
  return {core.values ? core.max_abs : NAN, periphery.psnr_db, periphery.mean_abs};
}

}  // namespace

optics::FoveationPlan plan_for(const Options& o, double m) {
  const graph::Plan p = compile(o, m, Kind::layered);
  // The same function the pass plans with, on the same parameters, profile and image size.
  const graph::PlannedPass& pass = p.passes.at(0);
  return passes::foveated_layers(pass.params, *p.display_profile, p.resources[size_t(pass.outputs.at("dst"))].size);
}

Measurement measure(gpu::Context& ctx, const Options& o, double m, const optics::FoveationPlan& plan) {
  const graph::Plan full_plan = compile(o, m, Kind::full), fov_plan = compile(o, m, Kind::layered),
                    post_plan = compile(o, m, Kind::post);
  graph::Executor full(ctx, full_plan), fov(ctx, fov_plan), post(ctx, post_plan);
  full.upload_inputs({});
  fov.upload_inputs({});
  post.upload_inputs({});
  const graph::PlannedPass& fp = fov_plan.passes.at(0);
  // The composite's reference: a copy of an image of its output's size (none when the display step reads the
  // layers and nothing is composited).
  const graph::PlannedResource& eye = fov_plan.resources[size_t(fp.outputs.at("dst"))];
  std::optional<graph::Plan> copy_plan;
  std::optional<graph::Executor> copy;
  int copy_pass = -1;
  if (!eye.layered()) {
    copy_plan = tool::copy_reference_plan(eye.size);
    copy.emplace(ctx, *copy_plan);
    copy->upload_inputs({});
    copy_pass = copy_plan->find_pass(tool::kCopyReferencePass);
  }
  std::vector<double> copy_ms, composite_over_copy;
  std::vector<double> full_ms, fov_ms, composite_ms, post_ms, layers_ms, full_show_ms, fov_show_ms;
  std::vector<std::vector<double>> layer_ms(plan.layers.size()), shading_ms(plan.layers.size()),
      composite_layer_ms(plan.layers.size());
  const int post_pass = post_plan.find_pass("post");
  // What each step of the foveated pass is, by its name (passes/foveated_raster/layers.hpp): a layer's draw or
  // shading, or the composite of a layer; any other step (the copy of the fovea's interior) is the fovea's
  // composite.
  struct StepRole {
    size_t layer = 0;
    bool composite = false, shading = false;
  };
  std::vector<StepRole> roles;
  for (int k = 0; k < fp.step_count; ++k) {
    const std::string& name = fov_plan.steps[size_t(fp.first_step + k)].name;
    StepRole role{0, true, false};
    for (size_t i = 0; i < plan.layers.size(); ++i) {
      if (name == passes::layer_draw_step(i) || name == passes::layer_shading_step(i))
        role = {i, false, name == passes::layer_shading_step(i)};
      else if (name == passes::composite_step(i))
        role = {i, true, false};
    }
    roles.push_back(role);
  }
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    const graph::FrameTiming a = full.run_frame();
    const graph::FrameTiming b = fov.run_frame();
    const graph::FrameTiming c = post.run_frame();
    const double copied = copy ? copy->run_frame().pass_ms[size_t(copy_pass)] : 0.0;
    if (f < o.warmup) continue;
    full_ms.push_back(a.pass_ms[0]);
    fov_ms.push_back(b.pass_ms[0]);
    post_ms.push_back(c.pass_ms[size_t(post_pass)]);
    if (o.display_step) full_show_ms.push_back(a.pass_ms.at(1)), fov_show_ms.push_back(b.pass_ms.at(1));
    double composite = 0;
    std::vector<double> layers(plan.layers.size(), 0.0), shading(plan.layers.size(), 0.0),
        composites(plan.layers.size(), 0.0);
    for (int k = 0; k < fp.step_count; ++k) {
      const double ms = b.step_ms[size_t(fp.first_step + k)];
      const StepRole& role = roles[size_t(k)];
      if (role.composite) {
        composite += ms;
        composites[role.layer] += ms;
      } else {
        layers[role.layer] += ms;
        if (role.shading) shading[role.layer] += ms;
      }
    }
    for (size_t c = 0; c < layers.size(); ++c) composite_layer_ms[c].push_back(composites[c]);
    for (size_t i = 0; i < layers.size(); ++i) layer_ms[i].push_back(layers[i]), shading_ms[i].push_back(shading[i]);
    layers_ms.push_back(b.pass_ms[0] - composite);
    composite_ms.push_back(composite);
    if (copy && copied > 0) copy_ms.push_back(copied), composite_over_copy.push_back(composite / copied);
  }
  Measurement r;
  r.full_ms = summarize(full_ms).median;
  r.foveated_ms = summarize(fov_ms).median;
  r.composite_ms = summarize(composite_ms).median;
  r.post_ms = summarize(post_ms).median;
  r.layers_ms = summarize(layers_ms).median;
  if (!copy_ms.empty()) {
    r.copy_ms = summarize(copy_ms).median;
    r.composite_over_copy = summarize(composite_over_copy).median;
  }
  if (o.display_step) {
    r.full_display_ms = summarize(full_show_ms).median;
    r.layered_display_ms = summarize(fov_show_ms).median;
  }
  for (const auto& l : layer_ms) r.layer_ms.push_back(summarize(l).median);
  for (const auto& l : shading_ms) r.layer_shading_ms.push_back(summarize(l).median);
  if (composite_ms.empty() || summarize(composite_ms).median > 0)
    for (const auto& l : composite_layer_ms) r.composite_layer_ms.push_back(summarize(l).median);
  const io::ImageF reference = full.read_output("image");
  const ImageError layered = compare(reference, fov.read_output("image"), plan, fp.params.number("blend_px"));
  // The post-process's own plan: --set fov.* and post.* change one pass each.
  const graph::PlannedPass& pp_pass = post_plan.passes[size_t(post_pass)];
  const optics::FoveationPlan post_layers = passes::foveated_layers(
      pp_pass.params, *post_plan.display_profile, post_plan.resources[size_t(pp_pass.inputs.at("src"))].size);
  const ImageError pp = compare(post.read_output("full"), post.read_output("image"), post_layers,
                                pp_pass.params.number("blend_px"));
  r.fovea_max_abs = layered.fovea_max_abs;
  r.periphery_psnr_db = layered.psnr_db;
  r.periphery_mean_abs = layered.mean_abs;
  r.post_fovea_max_abs = pp.fovea_max_abs;
  r.post_psnr_db = pp.psnr_db;
  r.post_mean_abs = pp.mean_abs;
  return r;
}

std::vector<GazeFrame> measure_moving_gaze(gpu::Context& ctx, const Options& o, double m) {
  const graph::Plan full_plan = compile(o, m, Kind::full, true), fov_plan = compile(o, m, Kind::layered, true);
  graph::FrameSourceOptions so;
  so.fps = o.fps;
  so.gaze_path = o.gaze_path;
  const graph::FrameSource source(so);
  graph::Executor full(ctx, full_plan), fov(ctx, fov_plan);
  full.upload_inputs({});
  fov.upload_inputs({});
  const graph::PlannedPass& fp = fov_plan.passes.at(0);
  const Extent size = fov_plan.resources[size_t(fp.outputs.at("dst"))].size;
  // The squares each frame's layers cover, from the planner the pass itself calls (optics::move_gaze).
  const optics::FoveationPlan rest = passes::foveated_layers(fp.params, *fov_plan.display_profile, size);
  const optics::FoveationGeometry geometry = passes::foveated_geometry(fp.params, *fov_plan.display_profile, size);
  const double blend_px = fp.params.number("blend_px");
  for (int f = 0; f < o.warmup; ++f) {
    full.run_frame(source.frame(0));
    fov.run_frame(source.frame(0));
  }
  std::vector<GazeFrame> out;
  for (int f = 0; f < o.frames; ++f) {
    const graph::FrameInputs in = source.frame(f);
    const graph::FrameTiming a = full.run_frame(in);
    const graph::FrameTiming b = fov.run_frame(in);
    GazeFrame g;
    g.frame = f;
    g.t_s = in.time_s;
    if (in.gaze[0]) g.u = in.gaze[0]->x, g.v = in.gaze[0]->y;
    g.full_ms = a.pass_ms[0];
    g.foveated_ms = b.pass_ms[0];
    const optics::FoveationPlan plan = passes::frame_layers(rest, geometry, in, 0);
    const ImageError e = compare(full.read_output("image"), fov.read_output("image"), plan, blend_px);
    g.fovea_max_abs = e.fovea_max_abs;
    g.periphery_psnr_db = e.psnr_db;
    g.analytic = plan.savings;  // display pixels over the pixels of the frame's clipped layers
    out.push_back(g);
    if ((f + 1) % 50 == 0) std::fprintf(stderr, "frame %d/%d\n", f + 1, o.frames);
  }
  return out;
}

}  // namespace vrg::fovea
