// `foveated_raster`: real per-layer downsampled rendering (Guenter et al. 2012, docs/foveation.md). Each layer
// of the foveation plan is drawn as its own raster step, at its own resolution, through the off-axis sub-frustum of
// its square, drawing only the objects inside that sub-frustum; one compute step then composites the layers into a
// full-resolution image (upsample, blend across each boundary). The fovea (factor 1) sees exactly the rays of a
// full-resolution render of the same eye. With `view_depth` connected, each layer also writes its linear view depth
// and those are composited the same way, for a depth-of-field pass after it.
#include <memory>
#include <optional>
#include <stdexcept>

#include "gpu/compute_kernel.hpp"
#include "gpu/context.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/composite.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "passes/raster/camera.hpp"
#include "scene/scene.hpp"
#include "passes/raster/scene_renderer.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

std::string color_name(size_t i) { return "layer" + std::to_string(i); }
std::string depth_name(size_t i) { return "layer" + std::to_string(i) + "_depth"; }
std::string view_name(size_t i) { return "layer" + std::to_string(i) + "_view"; }
// What layer i's draw writes: its color, depth and view depth, and deferred a G-buffer (raster's).
SceneTargets layer_targets(size_t i, bool view_depth) {
  const std::string n = "layer" + std::to_string(i);
  return {color_name(i), depth_name(i), view_depth ? view_name(i) : "", n + "_gbuffer_position", n + "_gbuffer_normal"};
}
bool deferred(const ShapeQuery& q) { return q.scene && deferred_shading(q.params, *q.scene, true); }

// Per frame: the head pose moves every layer's camera, the gaze moves the inner layers' squares (their sizes are
// allocated for any gaze, so nothing is reallocated) and their sub-frusta; culling and tessellation follow each
// layer's view.
class FoveatedRasterKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    display_ = k.resource("dst").size;
    plan_ = foveated_layers(k.pass.params, *k.plan.display_profile, display_);
    geometry_ = foveated_geometry(k.pass.params, *k.plan.display_profile, display_);
    eye_index_ = eye_index(k.pass.params);
    const scene::Scene s = pass_scene(k.pass, k.plan);
    full_ = pass_camera(k.pass, k.plan, s);
    view_depth_ = k.connected("view_depth");
    std::vector<std::pair<EyeCamera, Extent>> views;
    for (const optics::LayerPlan& l : plan_.layers) views.push_back({layer_camera(full_, l), l.render_px});
    // With layer_tessellation: scaled, each layer's own fixed tessellation: the scene's divided by the layer's sampling
    // factor (`tessellation: auto` already picks a level from each layer's own pixel size).
    std::vector<scene::Scene> layer_scenes;
    std::vector<int> levels;
    for (const optics::LayerPlan& l : plan_.layers) {
      scene::Scene ls = s;
      if (!s.tessellation_auto && k.pass.params.choice("layer_tessellation") == "scaled")
        ls.tessellation = scene::layer_tessellation(s.tessellation, l.sampling_factor);
      levels.push_back(ls.tessellation);
      layer_scenes.push_back(std::move(ls));
    }
    const auto meshes = scene_meshes(k.gpu, s, views, k.name("layers"), levels);
    const ShadingPath path = shading_path(k.pass.params, *k.plan.scene, k.gpu.is_cpu(), true);
    for (size_t i = 0; i < plan_.layers.size(); ++i) {
      renderers_.emplace_back(std::make_unique<SceneRenderer>(k.gpu, layer_scenes[i], meshes, full_.depth, k.slots,
                                                              view_depth_, path, k.name(color_name(i))));
      // The steps were planned from the same parameters and scene (deferred(q) below).
      if (renderers_.back()->deferred() != (k.pass.scratch.count(layer_targets(i, view_depth_).position) > 0))
        throw std::logic_error("foveated_raster: the shading path differs from the planned steps");
      renderers_.back()->bind(k, layer_targets(i, view_depth_));
    }
    const double blend = k.pass.params.number("blend_px");
    blend_px_ = blend;
    skip_hidden_ = k.pass.params.flag("skip_hidden");
    const auto full_size = [this](size_t i) { return full_density(i); };
    // An output whose readers read the layers directly is not composited (its image is never made).
    if (!k.resource("dst").layered()) composite_.emplace(k, plan_, blend, color_name, full_size);
    if (view_depth_ && !k.resource("view_depth").layered())
      depth_composite_.emplace(k, plan_, blend, view_name, full_size, "view_depth");
  }

  void update(FrameUpdate& u) override {
    const optics::FoveationPlan plan = frame_layers(plan_, geometry_, u.inputs, eye_index_);
    const EyeCamera full = u.inputs.head ? with_head_pose(full_, *u.inputs.head) : full_;
    for (size_t i = 0; i < renderers_.size(); ++i) {
      const optics::LayerPlan& l = plan.layers[i];
      const EyeCamera part = layer_camera(full, l);
      if (l.empty()) {
        // The square is off the image this frame: nothing to draw.
        u.rerecord |= renderers_[i]->update(u.slot, u.inputs.frame, part, {0, 0});
      } else if (full_density(i)) {
        // The fovea: the full-resolution render drawn over its square only, so each of its pixels is the full
        // render's pixel, bit for bit (its image is display-sized; only the square is drawn and read).
        const RenderArea area{l.x0, l.y0, l.render_px.width, l.render_px.height};
        u.rerecord |= renderers_[i]->update(u.slot, u.inputs.frame, full, display_, area, &part);
      } else {
        // The texels the next finer layer covers at full weight are read by no one: neither drawn nor shaded.
        RenderArea hole;
        if (skip_hidden_ && i > 0) {
          const optics::TexelRect h = optics::hidden_texels(l, plan.layers[i - 1], blend_px_);
          if (!h.empty()) hole = {h.x0, h.y0, uint32_t(h.x1 - h.x0), uint32_t(h.y1 - h.y0)};
        }
        u.rerecord |= renderers_[i]->update(u.slot, u.inputs.frame, part, l.render_px, {}, nullptr, hole);
      }
    }
    if (composite_) u.rerecord |= composite_->set_plan(u.slot, plan);
    if (depth_composite_) u.rerecord |= depth_composite_->set_plan(u.slot, plan);
    last_slot_ = u.slot;
    last_plan_ = plan;
  }

  void draw(const StepRecording& r, size_t i) const { renderers_[i]->record(r.cmd, r.slot); }
  void shade(const StepRecording& r, size_t i) const { renderers_[i]->record_shading(r.cmd, r.slot); }
  void composite(const StepRecording& r, size_t c) const { composite_->record(r.cmd, c, r.slot); }
  void depth_composite(const StepRecording& r, size_t c) const { depth_composite_->record(r.cmd, c, r.slot); }
  void composite_copy(const StepRecording& r) const { composite_->record_copy(r.cmd, r.slot); }
  void depth_composite_copy(const StepRecording& r) const { depth_composite_->record_copy(r.cmd, r.slot); }

  std::vector<std::pair<std::string, double>> counters() const override {
    std::vector<std::pair<std::string, double>> out;
    for (size_t i = 0; i < renderers_.size(); ++i) {
      const optics::LayerPlan& l = last_plan_.layers.empty() ? plan_.layers[i] : last_plan_.layers[i];
      out.push_back({color_name(i) + " objects drawn", double(renderers_[i]->drawn_objects(last_slot_))});
      out.push_back({color_name(i) + " x0", l.x0});
      out.push_back({color_name(i) + " y0", l.y0});
      out.push_back({color_name(i) + " x1", l.x1});
      out.push_back({color_name(i) + " y1", l.y1});
      out.push_back({color_name(i) + " hidden texels", double(renderers_[i]->hole_texels(last_slot_))});
    }
    return out;
  }

 private:
  bool full_density(size_t i) const { return fovea_full_size(plan_, i); }
  // The camera of a layer's square; an empty square keeps the full camera (it draws nothing).
  EyeCamera layer_camera(const EyeCamera& full, const optics::LayerPlan& l) const {
    if (l.empty()) return full;
    return sub_camera(full, display_, l.x0, l.y0, l.x1, l.y1);
  }

  Extent display_{};
  optics::FoveationPlan plan_, last_plan_;  // at the rest gaze; of the last frame
  optics::FoveationGeometry geometry_;
  EyeCamera full_;
  int eye_index_ = 0;
  int last_slot_ = 0;
  std::vector<std::unique_ptr<SceneRenderer>> renderers_;
  std::optional<LayerComposite> composite_, depth_composite_;
  bool view_depth_ = false;
  double blend_px_ = 0;
  bool skip_hidden_ = true;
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
  for (const ParamSpec& c : composite_params()) s.params.push_back(c);
  s.params.push_back({"layer_tessellation", ParamType::choice, "", 0, 0, ParamValue{std::string("same")}, "",
                      "a fixed scene tessellation in each layer: same (the scene's in every layer) or scaled (divided "
                      "by the layer's sampling factor, so triangle edges span as many layer pixels as full-resolution "
                      "ones, as tessellation: auto does; faster, coarser silhouettes: docs/foveation.md)",
                      {"same", "scaled"}});
  s.params.push_back({"skip_hidden", ParamType::boolean, "", 0, 1, ParamValue{true}, "",
                      "neither draw nor shade the texels of a layer that the next finer layer covers at full weight "
                      "(no reader needs them; docs/foveation.md, \"Hidden texels\")"});
  for (const ParamSpec& p : {eye_param(), shading_param(), depth_param("depth mapping of every layer"), target_param(),
                             depth_prepass_param(), deferred_param(true)})
    s.params.push_back(p);
  s.output_shape = [](const ShapeQuery& q, const std::string& slot) {
    return OutputShape{slot == "view_depth" ? Format::r32f : Format::rgba16f, true, display_of(q), true};
  };
  s.check = [](const ShapeQuery& q) {
    if (q.lacks_scene()) return std::vector<std::string>{"a foveated_raster pass needs a 'scene:' section in the graph"};
    std::vector<std::string> errors = plan_errors(q, display_of(q), "foveated_raster");
    if (q.scene)
      for (std::string& e : shading_path_errors(q.params, *q.scene)) errors.push_back(std::move(e));
    return errors;
  };
  s.notes = [](const ShapeQuery& q) {
    std::vector<std::string> out;
    const bool chosen = !q.params.has("deferred") || q.params.choice("deferred") == "auto";
    if (deferred(q) && chosen)
      out.push_back("shades its layers deferred (deferred: auto, for phong or flat shading with a backdrop and 64 or "
                    "more octaves; docs/shading.md)");
    return out;
  };
  // A reader whose slot takes layers (distort) reads the layers themselves when nothing needs the composite.
  s.layers = [](const ShapeQuery& q, const std::string& slot) {
    std::vector<std::string> out;
    if (const auto plan = plan_if_valid(q, display_of(q)))
      for (size_t i = 0; i < plan->layers.size(); ++i) out.push_back(slot == "view_depth" ? view_name(i) : color_name(i));
    return out;
  };
  s.scratch = [](const ShapeQuery& q) {
    std::vector<ScratchSpec> out;
    if (const auto plan = plan_if_valid(q, display_of(q)))
      for (size_t i = 0; i < plan->layers.size(); ++i) {
        const Extent size = layer_allocation(foveated_geometry(q.params, *q.profile, display_of(q)), *plan, i);
        out.push_back({color_name(i), {Format::rgba16f, size}});
        out.push_back({depth_name(i), {Format::d32, size}});
        if (q.connects("view_depth")) out.push_back({view_name(i), {Format::r32f, size}});
        for (ScratchSpec& g : gbuffer_scratch(layer_targets(i, q.connects("view_depth")), deferred(q), size))
          out.push_back(std::move(g));
      }
    return out;
  };
  // The floors: the outermost layer's composites carry theirs (add_composite_steps); the draws are raster work,
  // with no estimate.
  s.steps = [](const ShapeQuery& q) {
    std::vector<StepSpec> steps;
    const auto plan = plan_if_valid(q, display_of(q));
    const size_t n = plan ? plan->layers.size() : 0;
    using K = FoveatedRasterKernel;
    // Each layer's draw (deferred: into its G-buffer, then its shading step), inner first.
    for (size_t i = 0; i < n; ++i)
      for (StepSpec& st : scene_steps(layer_targets(i, q.connects("view_depth")), deferred(q), layer_draw_step(i),
                                      layer_shading_step(i),
                                      records<K>([i](K& k, const StepRecording& r) { k.draw(r, i); }),
                                      records<K>([i](K& k, const StepRecording& r) { k.shade(r, i); })))
        steps.push_back(std::move(st));
    // The fovea's interior is copied by transfer (its layers and the outputs have the same formats).
    const bool copy = plan && composites_by_copy(fovea_full_size(*plan, 0), Format::rgba16f, Format::rgba16f);
    add_composite_steps(steps, n, color_name, [](size_t c) {
      return records<K>([c](K& k, const StepRecording& r) { k.composite(r, c); });
    }, "dst", "composite", copy ? records<K>([](K& k, const StepRecording& r) { k.composite_copy(r); }) : StepRecordFn{});
    if (q.connects("view_depth"))
      add_composite_steps(steps, n, view_name, [](size_t c) {
        return records<K>([c](K& k, const StepRecording& r) { k.depth_composite(r, c); });
      }, "view_depth", "depth composite",
      copy ? records<K>([](K& k, const StepRecording& r) { k.depth_composite_copy(r); }) : StepRecordFn{});
    return steps;
  };
  return {s, [] { return std::make_unique<FoveatedRasterKernel>(); }};
}

}  // namespace vrg::passes
