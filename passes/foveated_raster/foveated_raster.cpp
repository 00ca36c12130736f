// `foveated_raster`: real per-layer downsampled rendering (Guenter et al. 2012, REFERENCE.md section 2). Each layer
// of the foveation plan is drawn as its own raster step, at its own resolution, through the off-axis sub-frustum of
// its square, drawing only the objects inside that sub-frustum; one compute step then composites the layers into a
// full-resolution image (upsample, blend across each boundary). The fovea (factor 1) sees exactly the rays of a
// full-resolution render of the same eye.
#include <cmath>
#include <memory>
#include <optional>

#include "gpu/check.hpp"
#include "gpu/compute_kernel.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "passes/raster/camera.hpp"
#include "passes/raster/scene_renderer.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

std::string color_name(size_t i) { return "layer" + std::to_string(i); }
std::string depth_name(size_t i) { return "layer" + std::to_string(i) + "_depth"; }
constexpr uint32_t kUpsampleBlock = 8;  // BLOCK in shaders/foveate_upsample.comp

class FoveatedRasterKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    const Extent display = k.resource("dst").size;
    plan_ = foveated_layers(p, *k.plan.display_profile, display);
    scene::Scene s = *k.plan.scene;
    if (p.has("shading")) s.shading = parse_shading(p.choice("shading"));
    const EyeCamera full =
        eye_camera(s, *k.plan.display_profile, parse_eye(p.choice("eye")), parse_depth_mode(p.choice("depth")));
    const size_t n = plan_.layers.size();
    for (size_t i = 0; i < n; ++i) {
      const optics::LayerPlan& l = plan_.layers[i];
      renderers_.emplace_back(std::make_unique<SceneRenderer>(k.gpu, s, sub_camera(full, display, l.x0, l.y0, l.x1, l.y1),
                                                              l.render_px, false, k.name(color_name(i))));
    }
    size_ = display;
    // Composite steps run from the outermost layer inward (see steps in the schema below).
    const std::vector<VkDescriptorType> bindings(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    // The outermost layer covers the whole image: the register-blocked upsample. When it has one texel per pixel
    // (a single layer) the general composite reads it exactly instead.
    const optics::LayerPlan& outer = plan_.layers.back();
    if (outer.render_px.width < display.width) {
      const double texels_per_px = double(outer.render_px.width) / display.width;
      const int window = int(std::ceil(kUpsampleBlock * texels_per_px)) + 2;
      upsample_.emplace(k.gpu, "foveate_upsample",
                        std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                        0u, std::vector<gpu::SpecConstant>{{0, window}}, k.name("upsample " + color_name(n - 1)));
      upsample_->bind_storage_image(0, k.image(color_name(n - 1)));
      upsample_->bind_storage_image(1, k.image("dst"));
    }
    for (size_t c = 0; c < n; ++c) {
      const size_t layer = n - 1 - c;
      const optics::LayerPlan& l = plan_.layers[layer];
      pushes_.push_back({{l.x0, l.y0, l.x1, l.y1}, {0, 0}, c == 0 ? 0.0f : float(p.number("blend_px")), 0});
      if (c == 0 && upsample_) {
        composites_.emplace_back(nullptr);  // the upsample stands in for it
        continue;
      }
      composites_.emplace_back(std::make_unique<gpu::ComputeKernel>(k.gpu, "foveate_composite_rgba16f", bindings,
                                                                    uint32_t(sizeof(Push)), std::vector<gpu::SpecConstant>{},
                                                                    k.name("composite " + color_name(layer))));
      composites_.back()->bind_storage_image(0, k.image(color_name(layer)));
      composites_.back()->bind_storage_image(1, k.image("dst"));
    }
  }

  void update(const KernelContext&, long long frame) override {
    for (auto& r : renderers_) r->update(frame);
  }

  void record(const KernelContext& k, VkCommandBuffer cmd, int step) override {
    const size_t n = renderers_.size();
    if (size_t(step) < n) {
      renderers_[size_t(step)]->record(cmd, k.image(color_name(size_t(step))), k.image(depth_name(size_t(step))), nullptr);
      return;
    }
    const size_t c = size_t(step) - n;
    if (c == 0 && upsample_) {
      upsample_->dispatch(cmd, groups(groups(size_.width, kUpsampleBlock), 8), groups(size_.height, 8));
      return;
    }
    const Push& push = pushes_[c];
    composites_[c]->dispatch(cmd, groups(uint32_t(push.rect[2] - push.rect[0]), 8),
                             groups(uint32_t(push.rect[3] - push.rect[1]), 8), &push);
  }

 private:
  using Push = CompositePush;
  optics::FoveationPlan plan_;
  std::vector<std::unique_ptr<SceneRenderer>> renderers_;
  std::vector<std::unique_ptr<gpu::ComputeKernel>> composites_;
  std::vector<Push> pushes_;
  std::optional<gpu::ComputeKernel> upsample_;
  Extent size_{};
};

Extent display_of(const ShapeQuery& q) { return q.display.value_or(Extent{1920, 1080}); }

}  // namespace

PassType foveated_raster_pass() {
  PassSchema s;
  s.type = "foveated_raster";
  s.summary = "Foveated rendering: each layer drawn at its own resolution through its sub-frustum, then composited.";
  s.kind = PassKind::raster;
  s.outputs = {{"dst", Use::storage_write, {Format::rgba16f}, "the composited full-resolution image, rgba16f"}};
  s.params = foveation_params();
  s.params.push_back({"blend_px", ParamType::number, "px", 0, 1024, ParamValue{16.0}, "",
                      "width of the blend band inside each inner layer's boundary"});
  s.params.push_back({"eye", ParamType::choice, "", 0, 0, ParamValue{std::string("mono")}, "", "mono, left or right eye",
                      {"mono", "left", "right"}});
  s.params.push_back({"shading", ParamType::choice, "", 0, 0, std::nullopt, "the scene's", "phong, gouraud or flat",
                      {"phong", "gouraud", "flat"}});
  s.params.push_back({"depth", ParamType::choice, "", 0, 0, ParamValue{std::string("reversed")}, "",
                      "depth mapping of every layer", {"reversed", "standard", "reversed_infinite"}});
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    return OutputShape{Format::rgba16f, true, q.display.value_or(Extent{1920, 1080}), true};
  };
  s.check = [](const ShapeQuery& q) {
    if (!q.has_scene) return std::vector<std::string>{"a foveated_raster pass needs a 'scene:' section in the graph"};
    return plan_errors(q, display_of(q), "foveated_raster");
  };
  s.scratch = [](const ShapeQuery& q) {
    std::vector<ScratchSpec> out;
    if (const auto plan = plan_if_valid(q, display_of(q)))
      for (size_t i = 0; i < plan->layers.size(); ++i) {
        out.push_back({color_name(i), {Format::rgba16f, plan->layers[i].render_px}});
        out.push_back({depth_name(i), {Format::d32, plan->layers[i].render_px}});
      }
    return out;
  };
  s.steps = [](const ShapeQuery& q) {
    std::vector<StepSpec> steps;
    const auto plan = plan_if_valid(q, display_of(q));
    const size_t n = plan ? plan->layers.size() : 0;
    for (size_t i = 0; i < n; ++i)
      steps.push_back({color_name(i), {{color_name(i), Use::color_attachment}, {depth_name(i), Use::depth_attachment}}, true});
    add_composite_steps(steps, n, color_name);
    return steps;
  };
  return {s, [] { return std::make_unique<FoveatedRasterKernel>(); }};
}

}  // namespace vrg::passes
