// `raster`: draws the scene (the lit Utah teapots) for one eye with the display profile's off-axis camera.
// Blinn-Phong with phong, gouraud or flat shading (docs/shading.md); reversed-Z by default. Outputs color
// (rgba16f), depth (d32) and, when connected, view_depth (r32f linear axial view depth in mm). Objects whose
// bounding sphere lies outside the eye's frustum are not drawn. Per-frame uniforms live in a uniform buffer
// (push constants stop at 128 B on lavapipe) and carry the deterministic spin of each object.
#include <memory>
#include <optional>
#include <stdexcept>

#include "gpu/context.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/raster/camera.hpp"
#include "passes/raster/scene_renderer.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

// What the draw writes: the outputs, and deferred a G-buffer of scratch images of the render's size.
SceneTargets targets(bool view_depth) {
  return {"color", "depth", view_depth ? "view_depth" : "", "gbuffer_position", "gbuffer_normal"};
}

// All attachments share one size: the `size` parameter, else the display's per-eye resolution.
Extent render_size(const ShapeQuery& q) {
  Extent size = q.display.value_or(Extent{1920, 1080});
  if (q.params.has("size")) size = {uint32_t(q.params.vec2("size")[0]), uint32_t(q.params.vec2("size")[1])};
  return target_size(q.params, q.profile, size);
}
bool deferred(const ShapeQuery& q) { return q.scene && deferred_shading(q.params, *q.scene, false); }

// Per frame: the eye's view follows the head pose; culling and tessellation follow the view.
class RasterKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const scene::Scene s = pass_scene(k.pass, k.plan);
    camera_ = pass_camera(k.pass, k.plan, s);
    size_ = k.resource("color").size;
    const ShadingPath path = shading_path(k.pass.params, *k.plan.scene, k.gpu.is_cpu(), false);
    const bool view_depth = k.connected("view_depth");
    renderer_.emplace(k.gpu, s, scene_meshes(k.gpu, s, {{camera_, size_}}, k.name("raster")), camera_.depth, k.slots,
                      view_depth, path, k.name("raster"));
    // The steps were planned from the same parameters and scene (deferred(q) below).
    if (renderer_->deferred() != (k.pass.scratch.count(targets(view_depth).position) > 0))
      throw std::logic_error("raster: the shading path differs from the planned steps");
    renderer_->bind(k, targets(view_depth));
  }
  void update(FrameUpdate& u) override {
    const EyeCamera cam = u.inputs.head ? with_head_pose(camera_, *u.inputs.head) : camera_;
    u.rerecord |= renderer_->update(u.slot, u.inputs.frame, cam, size_);
    last_slot_ = u.slot;
  }
  void draw(const StepRecording& r) const { renderer_->record(r.cmd, r.slot); }
  void shade(const StepRecording& r) const { renderer_->record_shading(r.cmd, r.slot); }
  std::vector<std::pair<std::string, double>> counters() const override {
    return {{"objects drawn", double(renderer_->drawn_objects(last_slot_))}};
  }

 private:
  EyeCamera camera_;
  Extent size_{};
  int last_slot_ = 0;
  std::optional<SceneRenderer> renderer_;
};

}  // namespace

PassType raster_pass() {
  PassSchema s;
  s.type = "raster";
  s.summary = "Draws the scene for one eye with the display profile's off-axis camera (Blinn-Phong).";
  s.kind = PassKind::raster;
  s.outputs = {{"color", Use::color_attachment, {Format::rgba16f}, "linear radiance, rgba16f"},
               {"depth", Use::depth_attachment, {Format::d32}, "the depth buffer of the chosen mapping"},
               {"view_depth", Use::color_attachment, {Format::r32f}, "linear axial view depth in mm", true}};
  s.params = {
      eye_param(),
      shading_param(),
      {"size", ParamType::ivec2, "px", 1, 16384, std::nullopt, "the display's per-eye resolution",
       "render resolution; the eye's frustum is the same at any size"},
      depth_param("depth mapping: reversed (default), standard, or reversed_infinite (far plane at infinity)"),
      target_param(),
      depth_prepass_param(),
      deferred_param(false),
  };
  s.output_shape = [](const ShapeQuery& q, const std::string& slot) {
    const Format f = slot == "depth" ? Format::d32 : slot == "view_depth" ? Format::r32f : Format::rgba16f;
    return OutputShape{f, true, render_size(q), true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (q.lacks_scene()) errors.push_back("a raster pass needs a 'scene:' section in the graph (for example preset: ee267)");
    if (q.params.choice("target") == "distortion" && q.params.has("size"))
      errors.push_back("give either 'size' or 'target: distortion' (which sets the size), not both");
    if (q.scene)
      for (std::string& e : shading_path_errors(q.params, *q.scene)) errors.push_back(std::move(e));
    return errors;
  };
  s.scratch = [](const ShapeQuery& q) {
    return gbuffer_scratch(targets(q.connects("view_depth")), deferred(q), render_size(q));
  };
  // Forward: one draw into the outputs. Deferred: the draw into the G-buffer, then the shading into the outputs.
  s.steps = [](const ShapeQuery& q) {
    using K = RasterKernel;
    return scene_steps(targets(q.connects("view_depth")), deferred(q), deferred(q) ? "draw" : "main", "shade",
                       records<K>(&K::draw), records<K>(&K::shade));
  };
  return {s, [] { return std::make_unique<RasterKernel>(); }};
}

}  // namespace vrg::passes
