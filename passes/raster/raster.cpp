// `raster`: draws the scene (the lit Utah teapots) for one eye with the display profile's off-axis camera.
// Blinn-Phong with phong, gouraud or flat shading (REFERENCE.md section 8); reversed-Z by default. Outputs color
// (rgba16f), depth (d32) and, when connected, view_depth (r32f linear axial view depth in mm). Objects whose
// bounding sphere lies outside the eye's frustum are not drawn. Per-frame uniforms live in a uniform buffer
// (push constants stop at 128 B on lavapipe) and carry the deterministic spin of each object.
#include <memory>
#include <optional>

#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/raster/camera.hpp"
#include "passes/raster/scene_renderer.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

class RasterKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const scene::Scene s = pass_scene(k.pass, k.plan);
    renderer_.emplace(k.gpu, s, pass_camera(k.pass, k.plan, s), k.resource("color").size, k.connected("view_depth"), k.name("raster"));
  }
  void update(const KernelContext&, long long frame) override { renderer_->update(frame); }
  void record(const KernelContext& k, VkCommandBuffer cmd, int) override {
    renderer_->record(cmd, k.image("color"), k.image("depth"),
                      k.connected("view_depth") ? &k.image("view_depth") : nullptr);
  }

 private:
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
  };
  s.output_shape = [](const ShapeQuery& q, const std::string& slot) {
    const Format f = slot == "depth" ? Format::d32 : slot == "view_depth" ? Format::r32f : Format::rgba16f;
    // All attachments share one size: the `size` parameter, else the display's per-eye resolution.
    Extent size = q.display.value_or(Extent{1920, 1080});
    if (q.params.has("size")) size = {uint32_t(q.params.vec2("size")[0]), uint32_t(q.params.vec2("size")[1])};
    return OutputShape{f, true, target_size(q.params, q.profile, size), true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (q.lacks_scene()) errors.push_back("a raster pass needs a 'scene:' section in the graph (for example preset: ee267)");
    if (q.params.choice("target") == "distortion" && q.params.has("size"))
      errors.push_back("give either 'size' or 'target: distortion' (which sets the size), not both");
    return errors;
  };
  return {s, [] { return std::make_unique<RasterKernel>(); }};
}

}  // namespace vrg::passes
