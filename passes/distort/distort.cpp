// `distort`: the headset panel image (docs/distortion.md). Both eyes side by side, each pre-warped with the
// barrel distortion that cancels its lens, per color channel for lateral chromatic aberration, black outside the
// rendered field. The model and its coefficients come from the display profile (`--set display.distortion.*`
// overrides them); the formulas are engine/optics/distortion's. Three evaluations: `analytic` (the model per pixel
// in a compute shader), `lut` (a per-channel sample map built once, interpolated per pixel) and `mesh` (a grid whose
// vertices carry each channel's sample position, computed on the CPU and drawn by the raster pipeline).
#include <algorithm>
#include <memory>
#include <optional>

#include "gpu/check.hpp"
#include "gpu/compute_kernel.hpp"
#include "gpu/context.hpp"
#include "gpu/graphics_pipeline.hpp"
#include "gpu/resources.hpp"
#include "gpu/uniform_ring.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "optics/stereo.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/layer_tiles.hpp"
#include "passes/distort/timewarp.hpp"
#include "passes/foveated_raster/layer_input.hpp"
#include "passes/raster/camera.hpp"

namespace vrg::passes {
namespace {

using namespace graph;


// The warp's numbers as shaders/distort.glsl's specialization constants (ids 10-32), fixed for the pipeline.
struct WarpConstants {
  std::vector<gpu::SpecConstant> spec;
  void add(uint32_t id, double v) { spec.push_back(gpu::SpecConstant::of_float(id, float(v))); }
};

// Where each eye's rendered image lies in its viewport (shaders/distort.comp's to_image): the viewport itself, or
// the wider field of a raster pass with `target: distortion`.
struct EyeField {
  glm::dvec2 origin{0, 0}, scale{1, 1};
  glm::dvec2 to_image(glm::dvec2 viewport_px) const { return (viewport_px - origin) * scale; }
};

optics::Eye eye_of(int e) { return e == 0 ? optics::Eye::left : optics::Eye::right; }
std::string slot_of(int e) { return e == 0 ? "left" : "right"; }  // the input slot of eye e

EyeField eye_field(const optics::DisplayProfile& profile, const optics::LensWarp& w, int eye, bool target) {
  if (!target) return {};
  const optics::DistortionTarget t = optics::distortion_target(profile, w, eye_of(eye));
  return {{t.x0, t.y0}, {t.size.width / (t.x1 - t.x0), t.size.height / (t.y1 - t.y0)}};
}

// distort `method: mesh` (shaders/distort_mesh.vert): one vertex per grid point of each eye's viewport.
struct MeshVertex {
  float panel_px[2];
  float sample_px[3][2];  // R, G, B: where the channel samples the eye image
};

class DistortKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const optics::DisplayProfile& profile = *k.plan.display_profile;
    const optics::LensWarp w = optics::lens_warp(profile);
    WarpConstants c;
    for (uint32_t i = 0; i < 4; ++i) c.add(10 + i, i < w.k.size() ? w.k[i] : 0.0);
    for (uint32_t i = 0; i < 3; ++i) c.add(14 + i, w.channel_scale[i]);
    // The eye's viewport on the panel: the eye image itself, unless it was rendered for the distortion target.
    const bool target = on_distortion_target(k.pass.params);
    const Extent viewport = target ? optics::eye_resolution(profile) : k.resource("left").size;
    // One rendered pixel per panel pixel: a panel pixel is width_mm / width_px wide, the model's unit is its
    // radius scale in mm.
    const double panel_pitch_mm = profile.width_mm / (2.0 * viewport.width);
    const float px_to_r = float(panel_pitch_mm / w.radius_scale_mm);
    c.add(17, px_to_r);
    c.spec.push_back({18, int32_t(w.model)});
    c.add(19, viewport.width), c.add(20, viewport.height);
    for (int e = 0; e < 2; ++e) {
      const glm::dvec2 lc = optics::lens_center_uv(profile, eye_of(e));
      centre_[e] = {lc.x * viewport.width, lc.y * viewport.height};
      field_[e] = eye_field(profile, w, e, target);
      const uint32_t f = 21 + 4 * uint32_t(e), m = 29 + 2 * uint32_t(e);
      c.add(f, float(field_[e].origin.x)), c.add(f + 1, float(field_[e].origin.y));
      c.add(f + 2, float(field_[e].scale.x)), c.add(f + 3, float(field_[e].scale.y));
      c.add(m, float(centre_[e].x)), c.add(m + 1, float(centre_[e].y));
    }
    size_ = k.resource("dst").size;
    viewport_ = viewport;
    // An eye image that foveated_raster would composite is read from its layers instead when nothing else needs it
    // (the compiler binds the slot to them: docs/foveation.md, "Reading the layers").
    for (int e = 0; e < 2; ++e)
      if (k.layers_producer(slot_of(e))) layers_[e].emplace(k, slot_of(e));
    // The rendered images' tan-angle bounds, for the timewarp's reprojection.
    timewarp_.emplace(k.gpu, k.slots,
                      std::array{target_tan_bounds(k.pass.params, profile, eye_of(0)),
                                 target_tan_bounds(k.pass.params, profile, eye_of(1))},
                      k.pass.params.flag("timewarp"), k.name("timewarp"));
    const gpu::SpecConstant timewarp_spec{5, timewarp_->enabled() ? 1 : 0};
    if (k.pass.params.choice("method") == "mesh") {
      prepare_mesh(k, w, viewport, px_to_r, timewarp_spec);
      return;
    }
    const bool lut = k.pass.params.choice("method") == "lut";
    const int32_t n = int32_t(k.pass.params.integer("lut_size"));
    const auto storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    std::vector<VkDescriptorType> bindings(lut ? 3 : 2, storage);
    bindings.push_back(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC);  // shaders/timewarp.glsl
    std::vector<gpu::SpecConstant> spec = c.spec;
    spec.push_back(timewarp_spec);
    if (lut) spec.push_back({0, n});
    // One kernel per eye, each reading its own image (shaders/distort.comp: EYE, id 33), or a kernel per tile
    // list reading its layer set at bindings 4-7 (binding 0, and 3 without a LUT, are unused there: given the
    // finest layer).
    for (int e = 0; e < 2; ++e) {
      std::vector<gpu::SpecConstant> eye_spec = spec;
      eye_spec.push_back({33, e});
      const std::string slot = slot_of(e);
      const uint32_t timewarp_binding = lut ? 3 : 2;
      std::vector<VkDescriptorType> eye_bindings = bindings;
      std::string shader = shader_for(lut ? "distort_lut" : "distort", k.resource(slot).format);
      if (layers_[e]) {
        for (const gpu::SpecConstant& c : layers_[e]->spec()) eye_spec.push_back(c);
        eye_bindings.resize(4 + kMaxLayers, storage);
        shader = shader_for(lut ? "distort_lut_layered" : "distort_layered", k.resource(slot).format);
        prepare_layered_eye(k, e, w, px_to_r, lut, shader, eye_bindings, eye_spec, timewarp_binding);
        continue;
      }
      eyes_[e].emplace(k.gpu, shader, eye_bindings, 0u, eye_spec, k.name("distort " + slot));
      eyes_[e]->bind_storage_image(0, k.image(slot));
      eyes_[e]->bind_storage_image(1, k.image("dst"));
      if (lut) eyes_[e]->bind_storage_image(2, k.image("lut"));
      eyes_[e]->bind_uniform_ring(timewarp_binding, timewarp_->ring());
    }
    if (lut) {
      lut_n_ = n;
      frame_.emplace(k.gpu, 16, k.slots, k.name("frame"));
      std::vector<gpu::SpecConstant> build_spec = c.spec;
      build_spec.push_back({0, n});
      build_.emplace(k.gpu, "distort_lut", std::vector<VkDescriptorType>{storage, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC},
                     0u, build_spec, k.name("lut"));
      build_->bind_storage_image(0, k.image("lut"));
      build_->bind_uniform_ring(1, *frame_);
    }
  }
  // The timewarp's rotation is written by the warp steps' hook (late_update), every frame and again late.
  // Each frame: a layer set's squares follow the gaze (push constants, so the slot is recorded again when they
  // move), and the LUT step's frame counter.
  void update(FrameUpdate& u) override {
    for (int e = 0; e < 2; ++e) {
      if (!layers_[e]) continue;
      // The tile lists follow the squares; with a timewarp every tile blends, whatever the squares.
      if (layers_[e]->update(u.slot, u.inputs)) {
        u.rerecord = true;
        if (tiles_[e]) tiles_[e]->update(u.slot, layers_[e]->push(u.slot));
      }
    }
    if (!frame_) return;
    const int32_t index = int32_t(std::min<long long>(u.submitted_before, 1 << 30));
    frame_->write(u.slot, index);
  }
  // The warp's hook, after update() each frame and again with the newest display pose just before the warp is
  // submitted (both eyes share one block, so only the first eye's step carries it).
  void late_update(FrameUpdate& u) {
    if (timewarp_->enabled()) timewarp_->update(u.slot, u.inputs);
  }

  // Step "lut": the sample map, on the first frame only (shaders/distort_lut.comp; kept in a history image).
  void record_lut(const StepRecording& r) const {
    build_->dispatch(r.cmd, groups(uint32_t(2 * lut_n_), 8), groups(uint32_t(lut_n_), 8), nullptr, r.slot);
  }
  // Step "warp" (mesh): the panel image, both eyes.
  void record_warp(const StepRecording& r) const { record_mesh(r.k, r.cmd, r.slot); }
  // Steps "left" and "right" (analytic, lut): that eye's half of the panel.
  void record_eye(const StepRecording& r, int e) const {
    if (!tiles_[e]) {
      eyes_[e]->dispatch(r.cmd, groups(viewport_.width, 8), groups(viewport_.height, 8), nullptr, r.slot);
      return;
    }
    // A layer set: one dispatch per tile list, blended tiles first (kernel 0), then each single layer's.
    tiles_[e]->dispatch(r.cmd, r.slot, layers_[e]->push(r.slot), layered_[e]);
  }

 private:
  void prepare_mesh(const KernelContext& k, const optics::LensWarp& w, Extent eye, double px_to_r,
                    gpu::SpecConstant timewarp_spec) {
    const uint32_t n = uint32_t(k.pass.params.integer("mesh_size"));
    std::vector<MeshVertex> vertices;
    std::vector<uint32_t> indices;
    for (int e = 0; e < 2; ++e) {
      const uint32_t base = uint32_t(vertices.size());
      const glm::dvec2 centre = centre_[e];
      for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
          // Grid points span the viewport's edges; pixel centres sit at +0.5, as in the analytic shader.
          const glm::dvec2 local{double(i) / (n - 1) * eye.width, double(j) / (n - 1) * eye.height};
          MeshVertex v{{float(local.x + e * eye.width), float(local.y)}, {}};
          for (int c = 0; c < 3; ++c) {
            const glm::dvec2 s = field_[e].to_image(optics::warped_sample_px(w, centre, px_to_r, local, c));
            v.sample_px[c][0] = float(s.x), v.sample_px[c][1] = float(s.y);
          }
          vertices.push_back(v);
        }
      for (uint32_t j = 0; j + 1 < n; ++j)
        for (uint32_t i = 0; i + 1 < n; ++i) {
          const uint32_t a = base + j * n + i, b = a + 1, c = a + n, d = c + 1;
          indices.insert(indices.end(), {a, b, c, b, d, c});
        }
    }
    index_count_ = uint32_t(indices.size() / 2);  // per eye
    vertices_ = gpu::Buffer::with_data(k.gpu, vertices.data(), vertices.size() * sizeof(MeshVertex),
                                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, k.name("mesh vertices"));
    indices_ = gpu::Buffer::with_data(k.gpu, indices.data(), indices.size() * sizeof(uint32_t),
                                      VK_BUFFER_USAGE_INDEX_BUFFER_BIT, k.name("mesh indices"));

    sampler_.emplace(k.gpu, k.name("eye sampler"));  // texelFetch: the shader filters, as the analytic one does
    gpu::GraphicsPipelineDesc d;
    d.vertex_shader = "distort_mesh_vert";
    d.fragment_shader = "distort_mesh_frag";
    d.vertex_stride = sizeof(MeshVertex);
    for (uint32_t a = 0; a < 4; ++a) d.attributes.push_back({a, 0, VK_FORMAT_R32G32_SFLOAT, a * 8});
    d.color_formats = {k.image("dst").vk_format()};
    d.bindings = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                  VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC};
    d.push_constant_bytes = sizeof(MeshPush);
    d.spec = {timewarp_spec};
    if (!layers_[0] && !layers_[1]) {
      // Both eyes in one pipeline, the eye a push constant.
      pipelines_[0].emplace(k.gpu, d, k.name("mesh"));
      pipelines_[0]->bind_sampled_image(0, k.image("left"), sampler_->handle());
      pipelines_[0]->bind_sampled_image(1, k.image("right"), sampler_->handle());
      pipelines_[0]->bind_uniform_ring(2, timewarp_->ring());
      return;
    }
    // A layer set: each eye a pipeline of its own, its layers at bindings 3-6 (shaders/distort_mesh.frag).
    for (int e = 0; e < 2; ++e) {
      gpu::GraphicsPipelineDesc de = d;
      de.push_constant_bytes = sizeof(MeshPush) + sizeof(LayerSetPush);
      if (layers_[e]) {
        de.fragment_shader = "distort_mesh_layered_frag";
        de.bindings.resize(3 + kMaxLayers, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
        for (const gpu::SpecConstant& c : layers_[e]->spec()) de.spec.push_back(c);
      }
      pipelines_[e].emplace(k.gpu, de, k.name(e == 0 ? "mesh left" : "mesh right"));
      if (layers_[e]) {
        for (uint32_t b = 0; b < 2; ++b) pipelines_[e]->bind_sampled_image(b, layers_[e]->image(0), sampler_->handle());
        for (uint32_t i = 0; i < kMaxLayers; ++i)
          pipelines_[e]->bind_sampled_image(3 + i, layers_[e]->image(i), sampler_->handle());
      } else {
        const gpu::Image& own = k.image(slot_of(e));  // the plain shader picks it by pc.eye
        for (uint32_t b = 0; b < 2; ++b) pipelines_[e]->bind_sampled_image(b, own, sampler_->handle());
      }
      pipelines_[e]->bind_uniform_ring(2, timewarp_->ring());
    }
  }

  // Eye e reads a layer set: a kernel per tile list (every layer blended, then each layer alone), and the tiles'
  // sample boxes, from the same warp the shader evaluates (optics::warped_sample_px) along each tile's border,
  // where a warp that keeps the order of radii puts its extremes.
  void prepare_layered_eye(const KernelContext& k, int e, const optics::LensWarp& w, double px_to_r, bool lut,
                           const std::string& shader, std::vector<VkDescriptorType> bindings,
                           const std::vector<gpu::SpecConstant>& spec, uint32_t timewarp_binding) {
    const std::string slot = slot_of(e);
    bindings.push_back(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);  // binding 8: the tile lists
    const uint32_t tiles_x = groups(viewport_.width, kLayerTile), tiles_y = groups(viewport_.height, kLayerTile);
    // The LUT interpolates the positions between its grid points; a margin covers what that moves them.
    const double margin = lut ? 4.0 : 1.0;
    std::vector<SampleBox> boxes;
    boxes.reserve(size_t(tiles_x) * tiles_y);
    for (uint32_t ty = 0; ty < tiles_y; ++ty)
      for (uint32_t tx = 0; tx < tiles_x; ++tx) {
        const uint32_t x0 = tx * kLayerTile, y0 = ty * kLayerTile;
        const uint32_t x1 = std::min(x0 + kLayerTile, viewport_.width) - 1, y1 = std::min(y0 + kLayerTile, viewport_.height) - 1;
        SampleBox b{1e30, 1e30, -1e30, -1e30};
        auto add = [&](uint32_t x, uint32_t y) {
          for (int c = 0; c < 3; ++c) {
            const glm::dvec2 p = field_[e].to_image(optics::warped_sample_px(w, centre_[e], px_to_r, {x + 0.5, y + 0.5}, c));
            b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y), b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
          }
        };
        for (uint32_t x = x0; x <= x1; ++x) add(x, y0), add(x, y1);
        for (uint32_t y = y0; y <= y1; ++y) add(x0, y), add(x1, y);
        boxes.push_back({b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin});
      }
    const size_t n = k.layers(slot).size();
    tiles_[e].emplace(k.gpu, k.slots, std::move(boxes), tiles_x, n, layers_[e]->blend_px(), k.resource(slot).size,
                      timewarp_->enabled() || blends_every_tile(k.pass.params), k.name("tiles " + slot));
    // Sorted here for the rest gaze, again in update() when the squares move. With a timewarp the samples move
    // with the head, so every tile blends and only the blended kernel is made.
    for (int s = 0; s < k.slots; ++s) tiles_[e]->update(s, layers_[e]->push(s));
    layered_[e] = list_kernels(k.gpu, shader, bindings, spec, tiles_[e]->last_list_layer(), k.name("distort " + slot),
                               [&](gpu::ComputeKernel& kernel) {
      kernel.bind_storage_image(0, layers_[e]->image(0));
      kernel.bind_storage_image(1, k.image("dst"));
      if (lut) kernel.bind_storage_image(2, k.image("lut"));
      else kernel.bind_storage_image(3, layers_[e]->image(0));
      for (uint32_t i = 0; i < kMaxLayers; ++i) kernel.bind_storage_image(4 + i, layers_[e]->image(i));
      kernel.bind_uniform_ring(timewarp_binding, timewarp_->ring());
      kernel.bind_storage_buffer(8, tiles_[e]->buffer());
    });
  }

  void record_mesh(const KernelContext& k, VkCommandBuffer cmd, int slot) const {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = k.image("dst").view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the two grids cover every panel pixel
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    pipelines_[0]->begin(cmd, size_.width, size_.height, 1, &color, nullptr, slot);
    gpu::GraphicsPipeline::bind_mesh(cmd, *vertices_, *indices_);
    for (int32_t e = 0; e < 2; ++e) {
      const gpu::GraphicsPipeline& p = pipelines_[1] ? *pipelines_[e] : *pipelines_[0];
      if (e == 1 && pipelines_[1]) p.bind(cmd, size_.width, size_.height, slot);
      MeshLayeredPush push{{{float(size_.width), float(size_.height)}, e}, {}};
      if (layers_[e]) push.layers = layers_[e]->push(slot);
      p.push(cmd, &push);
      vkCmdDrawIndexed(cmd, index_count_, 1, uint32_t(e) * index_count_, 0, 0);
    }
    vkCmdEndRendering(cmd);
  }

  struct MeshPush {  // shaders/distort_mesh.vert, .frag
    float panel_px[2];
    int32_t eye;
    int32_t pad = 0;
  };
  struct MeshLayeredPush {  // shaders/distort_mesh.frag with LAYERED: the layer set at offset 16
    MeshPush mesh;
    LayerSetPush layers;
  };
  glm::dvec2 centre_[2];
  EyeField field_[2];
  Extent size_{}, viewport_{};
  int32_t lut_n_ = 0;
  std::optional<gpu::Sampler> sampler_;  // before the pipeline whose descriptors name it
  std::optional<gpu::ComputeKernel> eyes_[2], build_;
  std::optional<gpu::UniformRing> frame_;
  std::optional<Timewarp> timewarp_;
  std::optional<gpu::Buffer> vertices_, indices_;
  std::optional<gpu::GraphicsPipeline> pipelines_[2];  // one for both eyes, or one per eye with a layer set
  std::optional<LayerInput> layers_[2];
  // A layer set read by the compute methods: the tile lists, and a kernel per list (passes/foveated_raster/layer_tiles.hpp).
  std::optional<LayerTiles> tiles_[2];
  std::vector<std::unique_ptr<gpu::ComputeKernel>> layered_[2];
  uint32_t index_count_ = 0;
};

}  // namespace

PassType distort_pass() {
  PassSchema s;
  s.type = "distort";
  s.summary = "Headset panel image: both eyes side by side, barrel pre-warped per channel around each lens centre.";
  SlotSpec left{"left", Use::storage_read, rgba_formats(),
                "the left eye's image: its viewport at one pixel per panel pixel, or the distortion target"};
  SlotSpec right{"right", Use::storage_read, rgba_formats(), "the right eye's image (size and format of left)"};
  right.same_size_as = "left";
  left.reads_layers = right.reads_layers = true;
  s.inputs = {left, right};
  s.outputs = {{"dst", Use::storage_write, {Format::rgba16f}, "the panel image: both eye viewports side by side, rgba16f"}};
  s.params = {{"method", ParamType::choice, "", 0, 0, ParamValue{std::string("analytic")}, "",
               "analytic: the model per pixel; lut: sample positions interpolated from an N x N map per eye and "
               "channel, built once; mesh: an N x N grid per eye carrying each channel's sample position, drawn "
               "by the raster pipeline", {"analytic", "lut", "mesh"}},
              {"lut_size", ParamType::integer, "", 2, 512, ParamValue{32LL}, "", "lut: grid points per side"},
              {"mesh_size", ParamType::integer, "", 2, 512, ParamValue{32LL}, "", "mesh: grid points per side"},
              target_param("the eye images' field: viewport (the panel half, one pixel per panel pixel) or "
                           "distortion (raster passes with target: distortion, at the size vrgraph optics reports)"),
              {"read_layers", ParamType::boolean, "", 0, 1, ParamValue{true}, "",
               "an eye image from foveated_raster that nothing else reads is not composited: this pass samples its "
               "layers directly (docs/foveation.md); false: read the composited image"},
              layer_tiles_param(),
              {"timewarp", ParamType::boolean, "", 0, 1, ParamValue{false}, "",
               "rotational reprojection: rotate the samples from the frame's render pose to its display pose, read "
               "just before this step is submitted (hmdview turns it on)"}};
  s.scratch = [](const ShapeQuery& q) {
    std::vector<ScratchSpec> out;
    const uint32_t n = uint32_t(q.params.integer("lut_size"));
    if (q.params.choice("method") == "lut") out.push_back({"lut", {Format::rgba32f, {2 * n, 2 * n}}, true});
    return out;
  };
  s.steps = [](const ShapeQuery& q) {
    std::vector<StepSpec> steps;
    // With timewarp the warp is a late step: its hook runs again with the newest pose just before it is submitted.
    const bool timewarp = q.params.flag("timewarp");
    const StepUpdateFn late_fn =
        timewarp ? updates<DistortKernel>([](DistortKernel& k, FrameUpdate& u) { k.late_update(u); }) : nullptr;
    if (q.params.choice("method") == "mesh") {
      const StepRecordFn warp_fn = records<DistortKernel>([](DistortKernel& k, const StepRecording& r) { k.record_warp(r); });
      StepSpec draw{"warp", {{"left", Use::sampled_read}, {"right", Use::sampled_read}, {"dst", Use::color_attachment}},
                    true, warp_fn, late_fn, timewarp};
      return std::vector<StepSpec>{draw};
    }
    const bool lut = q.params.choice("method") == "lut";
    if (lut)
      steps.push_back({"lut", {{"lut", Use::storage_read_write}}, false,
                       records<DistortKernel>([](DistortKernel& k, const StepRecording& r) { k.record_lut(r); })});
    // One step per eye, each writing its half of the panel.
    for (int e = 0; e < 2; ++e) {
      const std::string slot = slot_of(e);
      StepSpec warp{slot, {{slot, Use::storage_read}, {"dst", Use::storage_write}}, false,
                    records<DistortKernel>([e](DistortKernel& k, const StepRecording& r) { k.record_eye(r, e); }),
                    e == 0 ? late_fn : nullptr, timewarp};
      if (lut) warp.uses.push_back({"lut", Use::storage_read});
      steps.push_back(warp);
    }
    return steps;
  };
  // Every panel pixel reads its eye image once per color channel (three positions, lateral chromatic aberration)
  // and is written once: two copies of the panel. Each eye's step writes half of it; the LUT is small.
  s.floor_bytes = [](const FloorQuery& q) {
    if (q.step == "lut" || q.pixels("left") == 0) return 0.0;
    const double eye_texel = double(q.bytes("left")) / double(q.pixels("left"));
    const double panel = q.step == "warp" ? 1.0 : 0.5;  // the share of the panel the step writes
    return panel * (3.0 * eye_texel * double(q.pixels("dst")) + double(q.bytes("dst")));
  };
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    const Extent e = on_distortion_target(q.params) && q.profile ? optics::eye_resolution(*q.profile) : q.inputs.at("left").size;
    return OutputShape{Format::rgba16f, true, Extent{2 * e.width, e.height}, true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (q.lacks_profile()) errors.push_back("a distort pass needs a headset profile ('display:')");
    if (q.profile && on_distortion_target(q.params) && q.inputs.count("left")) {
      const Extent want = optics::distortion_target(*q.profile, optics::lens_warp(*q.profile), optics::Eye::left).size;
      const Extent got = q.inputs.at("left").size;
      if (!(got == want))
        errors.push_back("with 'target: distortion' the eye images must be " + extent_string(want) +
                         " (the render target vrgraph optics reports; raster 'target: distortion' renders it), got " +
                         extent_string(got));
    }
    for (const std::string& e : same_format(q, "left", "right")) errors.push_back(e);
    return errors;
  };
  return {s, [] { return std::make_unique<DistortKernel>(); }};
}

}  // namespace vrg::passes
