// `foveated_raster`: real per-layer downsampled rendering (Guenter et al. 2012, REFERENCE.md section 2). Each layer
// of the foveation plan is drawn as its own raster step, at its own resolution, through the off-axis sub-frustum of
// its square, drawing only the objects inside that sub-frustum; one compute step then composites the layers into a
// full-resolution image (upsample, blend across each boundary). The fovea (factor 1) sees exactly the rays of a
// full-resolution render of the same eye. With `view_depth` connected, each layer also writes its linear view depth
// and those are composited the same way, for a depth-of-field pass after it.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/composite.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "passes/raster/camera.hpp"
#include "passes/raster/scene_renderer.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

std::string color_name(size_t i) { return "layer" + std::to_string(i); }
std::string depth_name(size_t i) { return "layer" + std::to_string(i) + "_depth"; }
std::string view_name(size_t i) { return "layer" + std::to_string(i) + "_view"; }

class FoveatedRasterKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const Extent display = k.resource("dst").size;
    plan_ = foveated_layers(k.pass.params, *k.plan.display_profile, display);
    const scene::Scene s = pass_scene(k.pass, k.plan);
    const EyeCamera full = pass_camera(k.pass, k.plan, s);
    view_depth_ = k.connected("view_depth");
    for (size_t i = 0; i < plan_.layers.size(); ++i) {
      const optics::LayerPlan& l = plan_.layers[i];
      renderers_.emplace_back(std::make_unique<SceneRenderer>(k.gpu, s, sub_camera(full, display, l.x0, l.y0, l.x1, l.y1),
                                                              l.render_px, view_depth_, k.name(color_name(i))));
    }
    const double blend = k.pass.params.number("blend_px");
    composite_.emplace(k, plan_, blend, color_name, [](size_t) { return false; });
    if (view_depth_) depth_composite_.emplace(k, plan_, blend, view_name, [](size_t) { return false; }, "view_depth");
  }

  void update(const KernelContext&, long long frame) override {
    for (auto& r : renderers_) r->update(frame);
  }

  void record(const KernelContext& k, VkCommandBuffer cmd, int step) override {
    const size_t n = renderers_.size(), i = size_t(step);
    if (i < n)
      renderers_[i]->record(cmd, k.image(color_name(i)), k.image(depth_name(i)), view_depth_ ? &k.image(view_name(i)) : nullptr);
    else if (i < 2 * n)
      composite_->record(cmd, i - n);
    else
      depth_composite_->record(cmd, i - 2 * n);
  }

 private:
  optics::FoveationPlan plan_;
  std::vector<std::unique_ptr<SceneRenderer>> renderers_;
  std::optional<LayerComposite> composite_, depth_composite_;
  bool view_depth_ = false;
};

// The composited image: the display's eye size, or the distortion target's.
Extent display_of(const ShapeQuery& q) { return target_size(q.params, q.profile, q.display.value_or(Extent{1920, 1080})); }

}  // namespace

PassType foveated_raster_pass() {
  PassSchema s;
  s.type = "foveated_raster";
  s.summary = "Foveated rendering: each layer drawn at its own resolution through its sub-frustum, then composited.";
  s.kind = PassKind::raster;
  s.outputs = {{"dst", Use::storage_write, {Format::rgba16f}, "the composited full-resolution image, rgba16f"},
               {"view_depth", Use::storage_write, {Format::r32f},
                "linear axial view depth in mm, composited from the layers like the color", true}};
  s.params = foveation_params();
  s.params.push_back({"blend_px", ParamType::number, "px", 0, 1024, ParamValue{16.0}, "",
                      "width of the blend band inside each inner layer's boundary"});
  for (const ParamSpec& p : {eye_param(), shading_param(), depth_param("depth mapping of every layer"), target_param()})
    s.params.push_back(p);
  s.output_shape = [](const ShapeQuery& q, const std::string& slot) {
    return OutputShape{slot == "view_depth" ? Format::r32f : Format::rgba16f, true, display_of(q), true};
  };
  s.check = [](const ShapeQuery& q) {
    if (q.lacks_scene()) return std::vector<std::string>{"a foveated_raster pass needs a 'scene:' section in the graph"};
    return plan_errors(q, display_of(q), "foveated_raster");
  };
  s.scratch = [](const ShapeQuery& q) {
    std::vector<ScratchSpec> out;
    if (const auto plan = plan_if_valid(q, display_of(q)))
      for (size_t i = 0; i < plan->layers.size(); ++i) {
        out.push_back({color_name(i), {Format::rgba16f, plan->layers[i].render_px}});
        out.push_back({depth_name(i), {Format::d32, plan->layers[i].render_px}});
        if (q.connects("view_depth")) out.push_back({view_name(i), {Format::r32f, plan->layers[i].render_px}});
      }
    return out;
  };
  s.steps = [](const ShapeQuery& q) {
    std::vector<StepSpec> steps;
    const auto plan = plan_if_valid(q, display_of(q));
    const size_t n = plan ? plan->layers.size() : 0;
    for (size_t i = 0; i < n; ++i) {
      StepSpec draw{color_name(i), {{color_name(i), Use::color_attachment}, {depth_name(i), Use::depth_attachment}}, true};
      if (q.connects("view_depth")) draw.uses.push_back({view_name(i), Use::color_attachment});
      steps.push_back(draw);
    }
    add_composite_steps(steps, n, color_name);
    if (q.connects("view_depth")) add_composite_steps(steps, n, view_name, "view_depth", "depth composite");
    return steps;
  };
  return {s, [] { return std::make_unique<FoveatedRasterKernel>(); }};
}

}  // namespace vrg::passes
