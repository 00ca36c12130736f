// `dof`: gather depth of field (docs/dof.md). Tile classification first: one full-resolution pass reads depth and
// writes the largest circle of confusion per tile column, and the sharp color is copied through (by transfer where
// the formats match); a reduction gives the largest per 16x16 tile, and a 3x3 dilation of it lists the tiles whose
// neighbourhood blurs, for the disc or, with a spiral, for whichever of the two is cheaper, and the tiles around
// them whose distances the gathers read. The gathers are dispatched indirectly over those lists only, one workgroup
// per tile, so a scene entirely in focus costs the classification and the copy. They take every pixel of the disc
// (EE267) or a golden-angle spiral of N taps, with occlusion handled by comparing each sample's own circle of
// confusion with its distance (shaders/dof_gather.comp).
//
// Distances: `distance: axial` (the view depth) or `euclidean` (along the pixel's ray). The circle of confusion is
// the angular form of optics/dof.hpp, seen on the display profile's screen (its pixel pitch and distance; for a
// headset the magnified pixel on the virtual image).
//
// Both inputs may be a foveated layer set (docs/foveation.md, "Reading the layers"; read_layers, at full
// resolution), so a foveated eye needs no composite of its color or view depth. The depth steps then sample the
// view depth layers at each pixel's centre (shaders/dof.glsl, LAYERED_DEPTH; the classification by 64x16 blocks
// sorted by the layers they read), and the copy step resolves the color layers into the output
// (passes/foveated_raster/layer_resolve.hpp), which the sharp step copies over the tiles the gathers read.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "gpu/check.hpp"
#include "gpu/compute_kernel.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "gpu/uniform_ring.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/depth.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/layer_input.hpp"
#include "passes/foveated_raster/layer_resolve.hpp"
#include "passes/foveated_raster/layer_tiles.hpp"
#include "passes/raster/camera.hpp"
#include "scene/scene.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

constexpr uint32_t kTile = 16;  // shaders/dof_tiles.comp

// shaders/dof.glsl's specialization constants: what a pipeline's circle of confusion needs.
struct DofConstants {
  bool linear = false, euclidean = false;
  float tan_frustum[4]{};
  float inv_scale = 1, inv_offset = 0;
  float pupil_mm = 0, inv_focus = 0, px_per_radian = 1, max_radius_px = 0;
  std::vector<gpu::SpecConstant> spec() const {
    std::vector<gpu::SpecConstant> s{{1, linear ? 1 : 0}, {2, euclidean ? 1 : 0}};
    const float values[] = {tan_frustum[0], tan_frustum[1], tan_frustum[2], tan_frustum[3], inv_scale,
                            inv_offset,     pupil_mm,       inv_focus,      px_per_radian, max_radius_px};
    for (uint32_t i = 0; i < 10; ++i) s.push_back(gpu::SpecConstant::of_float(10 + i, values[i]));
    return s;
  }
};

struct FrameBlock {  // shaders/dof_focus.comp's Frame, one per frame slot
  int32_t index;
  float smoothing;
  int32_t focus_px[2];  // >= 0: focus on the depth under this pixel (the gaze point); -1: focus_mm
};

Extent tiles_of(Extent e) { return {groups(e.width, kTile), groups(e.height, kTile)}; }
// The largest circle of confusion per 1x16 tile column (shaders/dof_tiles.comp).
Extent columns_of(Extent e) { return {e.width, groups(e.height, kTile)}; }
// shaders/dof_tiles.glsl: three lists (the tiles to gather over the disc, the tiles whose distances the gathers
// read, the tiles to gather over the spiral), each a VkDispatchIndirectCommand and the tile count (16 bytes), then
// one uint per tile.
uint64_t list_bytes(Extent e) { return 16 + 4 * uint64_t(tiles_of(e).pixels()); }
uint64_t tile_list_bytes(Extent e) { return 3 * list_bytes(e); }

// The classification's blocks where the depth is a layer set: a workgroup of shaders/dof_tiles.comp, 64 columns of
// one tile row, sorted by the layers their pixel centres read (pixel_tile_boxes).
constexpr uint32_t kBlockWidth = 64;

// A layered depth shader's bindings (shaders/dof.glsl, shaders/CMakeLists.txt): its `own`, the depth's binding 0
// a storage image (it holds a layer, so that it has an image), then the four view depth layers, and with `lists`
// the block lists.
std::vector<VkDescriptorType> with_depth_layers(std::vector<VkDescriptorType> own, bool lists) {
  own[0] = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  own.insert(own.end(), kMaxLayers, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
  if (lists) own.push_back(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  return own;
}

// The disc's edge (reach + 0.5) from which it holds more than `taps` taps besides the centre (shaders/dof_dilate.comp:
// below it a tile is gathered over the disc instead of the spiral). The taps test float32 distances, so these are
// too.
float disc_edge_beyond(int taps) {
  std::vector<float> d;
  for (int y = -17; y <= 17; ++y)
    for (int x = -17; x <= 17; ++x)
      if (x != 0 || y != 0) d.push_back(std::sqrt(float(x * x + y * y)));
  std::sort(d.begin(), d.end());
  // The disc of edge e holds every distance <= e: more than `taps` once e reaches d[taps].
  return size_t(taps) < d.size() && d[size_t(taps)] <= 16.5f ? d[size_t(taps)] : 1e30f;
}

// What a spiral tap costs in disc taps (docs/dof.md, measured on lavapipe over a plane at one distance: 4.1 to
// 4.3 ms per tap over a 1080p frame against 2.9 to 3.1 for the disc's row-by-row taps, whose neighbours share cache
// lines). A tile takes the spiral only where its disc has more than this many times the spiral's taps, so a
// spiral setting is never slower than the disc.
constexpr double kSpiralTapCost = 1.5;

// The sharp color reaches the output by vkCmdCopyImage where the formats match: on lavapipe a transfer copy of an
// image costs about a fifth of a compute copy (docs/platform.md). Another output format needs the compute copy's
// conversion.
bool copies_by_transfer(const ImageShape& color, Format dst) { return !color.layers && color.format == dst; }

Format dst_format(const ParamSet& p) { return p.choice("output_format") == "rgba32f" ? Format::rgba32f : Format::rgba16f; }

// Half resolution reads the color and the distances at every pixel, so it takes composited inputs; so does an rgba32f
// output, the float32 reference, which must see the composite's rgba16f values (a resolve into it would not round).
bool layers_allowed(const ParamSet& p) { return !p.flag("half_res") && dst_format(p) != Format::rgba32f; }

class DofKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    const Extent size = k.resource("color").size;
    const optics::PixelView view = optics::pixel_view(*k.plan.display_profile);
    DofConstants u;
    u.linear = k.resource("depth").format == Format::r32f;
    const scene::Scene* s = k.plan.scene.get();
    const double near_mm = p.has("near_mm") ? p.number("near_mm") : s ? s->camera.near_mm : 100.0;
    const double far_mm = p.has("far_mm") ? p.number("far_mm") : s ? s->camera.far_mm : 100000.0;
    const optics::InverseDepth inv = optics::inverse_depth(near_mm, far_mm, parse_depth_mode(p.choice("depth_mapping")));
    u.inv_scale = float(inv.scale), u.inv_offset = float(inv.offset);
    u.euclidean = p.choice("distance") == "euclidean";
    u.pupil_mm = float(p.number("pupil_mm"));
    u.px_per_radian = float(0.5 * view.distance_mm / view.pitch_mm);
    u.max_radius_px = float(p.integer("max_radius_px"));
    const int taps = p.choice("samples") == "disc" ? 0 : int(p.integer("taps"));
    half_ = p.flag("half_res");
    fixed_focus_ = p.has("focus_mm");
    if (fixed_focus_) {
      u.inv_focus = std::isfinite(p.number("focus_mm")) ? float(1.0 / p.number("focus_mm")) : 0.0f;
      rest_gaze_px_ = {-1, -1};
    } else {  // focus on the depth under the gaze point: the parameter's, or the frame's gaze (update)
      const Vec2 g = p.has("gaze") ? p.vec2("gaze") : Vec2{size.width / 2.0, size.height / 2.0};
      rest_gaze_px_ = {g[0], g[1]};
    }
    eye_index_ = eye_index(p);
    // The frustum for Euclidean distances: the display profile's, for the eye.
    const optics::DisplayProfile& display = *k.plan.display_profile;
    const optics::Eye eye = parse_eye(p.choice("eye"));
    const std::array<float, 4> tan = target_tan_bounds(p, display, eye);
    std::copy(tan.begin(), tan.end(), u.tan_frustum);
    const std::vector<gpu::SpecConstant> spec = u.spec();
    std::vector<gpu::SpecConstant> layered_spec = spec;
    if (k.layers_producer("depth")) {
      depth_layers_.emplace(k, "depth");
      for (const gpu::SpecConstant& c : depth_layers_->spec()) layered_spec.push_back(c);
      depth_blocks_.emplace(k.gpu, k.slots, pixel_tile_boxes(size, 0.0, kBlockWidth, kTile), groups(size.width, kBlockWidth),
                            k.layers("depth").size(), depth_layers_->blend_px(), size, blends_every_tile(p),
                            k.name("blocks"));
      for (int s = 0; s < k.slots; ++s) depth_blocks_->update(s, depth_layers_->push(s));
    } else {
      sampler_.emplace(k.gpu, k.name("depth sampler"));
    }
    // Binds the depth slot: the image at binding 0, or its layers after the kernel's `own` bindings
    // (with_depth_layers).
    auto bind_depth = [&](gpu::ComputeKernel& kernel, uint32_t own) {
      if (!depth_layers_) return kernel.bind_sampled_image(0, k.image("depth"), sampler_->handle());
      kernel.bind_storage_image(0, depth_layers_->image(0));
      for (uint32_t i = 0; i < kMaxLayers; ++i) kernel.bind_storage_image(own + i, depth_layers_->image(i));
    };
    const bool layered_depth = depth_layers_.has_value();
    // The kernel of a step that reads the depth at single pixels: `shader`, or its variant reading the layers.
    auto depth_kernel = [&](std::optional<gpu::ComputeKernel>& kernel, const std::string& shader,
                            const std::vector<VkDescriptorType>& own, const std::string& what) {
      if (!layered_depth) kernel.emplace(k.gpu, shader, own, 0u, spec, k.name(what));
      else kernel.emplace(k.gpu, shader + "_layered", with_depth_layers(own, false), uint32_t(sizeof(TiledPush)),
                          layered_spec, k.name(what));
      bind_depth(*kernel, uint32_t(own.size()));
    };

    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    // The frame's focus, smoothed over frames in a 1x1 history (shaders/dof_focus.comp); every later step reads it.
    frame_.emplace(k.gpu, sizeof(FrameBlock), k.slots, k.name("frame"));
    smoothing_ = float(p.number("focus_smoothing"));
    depth_kernel(focus_, "dof_focus", {sampled, storage, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC}, "focus");
    focus_->bind_storage_image(1, k.image("focus"));
    focus_->bind_uniform_ring(2, *frame_);
    const Format color_format = k.resource("color").format;
    const VkDescriptorType list = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    // At full resolution the copy step copies the sharp color through (the gather overwrites the tiles that blur)
    // and the distances step writes the distances the gather reads; at half resolution the tiles step writes every
    // distance and the upsample writes every pixel.
    const std::vector<VkDescriptorType> tiles_bindings{sampled, storage, storage, storage};
    auto bind_tiles = [&](gpu::ComputeKernel& kernel) {
      bind_depth(kernel, uint32_t(tiles_bindings.size()));
      kernel.bind_storage_image(1, k.image("columns"));
      if (half_) kernel.bind_storage_image(2, k.image("inv_distances"));
      kernel.bind_storage_image(3, k.image("focus"));
      if (depth_blocks_) kernel.bind_storage_buffer(8, depth_blocks_->buffer());
    };
    if (layered_depth) {  // a kernel per block list (the blended blocks', then each layer's alone)
      tile_kernels_ = list_kernels(k.gpu, "dof_tiles_layered", with_depth_layers(tiles_bindings, true), layered_spec,
                                   depth_blocks_->last_list_layer(), k.name("tiles"), bind_tiles);
    } else {
      tiles_.emplace(k.gpu, half_ ? "dof_tiles_distances" : "dof_tiles", tiles_bindings, 0u, spec, k.name("tiles"));
      bind_tiles(*tiles_);
    }
    const bool layered_color = k.layers_producer("color") != nullptr;
    transfer_copy_ = copies_by_transfer({color_format, size, layered_color}, k.resource("dst").format);
    if (layered_color) {
      color_layers_.emplace(k, "color", k.image("dst"), std::vector<gpu::SpecConstant>{{0, 0}, {1, 0}});
      sharp_.emplace(k.gpu, shader_for("dof_sharp", k.resource("dst").format),
                     std::vector<VkDescriptorType>{storage, storage, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, 0u,
                     std::vector<gpu::SpecConstant>{}, k.name("sharp"));
      sharp_->bind_storage_image(0, k.image("dst"));
      sharp_->bind_storage_image(1, k.image("sharp"));
      sharp_->bind_storage_buffer(2, k.buffer("tile_list"));
    } else if (!half_ && !transfer_copy_) {
      copy_.emplace(k.gpu, shader_for("copy", color_format), std::vector<VkDescriptorType>{storage, storage}, 0u,
                    std::vector<gpu::SpecConstant>{}, k.name("copy"));
      copy_->bind_storage_image(0, k.image("color"));
      copy_->bind_storage_image(1, k.image("dst"));
    }
    reduce_.emplace(k.gpu, "dof_reduce", std::vector<VkDescriptorType>{storage, storage, list}, 0u,
                    std::vector<gpu::SpecConstant>{}, k.name("reduce"));
    reduce_->bind_storage_image(0, k.image("columns"));
    reduce_->bind_storage_image(1, k.image("tiles"));
    reduce_->bind_storage_buffer(2, k.buffer("tile_list"));
    spiral_taps_ = taps > 0;
    dilate_.emplace(k.gpu, "dof_dilate", std::vector<VkDescriptorType>{storage, storage, list}, 0u,
                    std::vector<gpu::SpecConstant>{{0, half_ ? 0 : 1}, {1, spiral_taps_ ? 1 : 0},
                                                   gpu::SpecConstant::of_float(2, disc_edge_beyond(int(kSpiralTapCost * taps))),
                                                   gpu::SpecConstant::of_float(3, half_ ? 0.5f : 1.0f)},
                    k.name("dilate"));
    dilate_->bind_storage_image(0, k.image("tiles"));
    dilate_->bind_storage_image(1, k.image("near_tiles"));
    dilate_->bind_storage_buffer(2, k.buffer("tile_list"));
    if (!half_) {
      depth_kernel(distances_, "dof_distances", {sampled, storage, list}, "distances");
      distances_->bind_storage_image(1, k.image("inv_distances"));
      distances_->bind_storage_buffer(2, k.buffer("tile_list"));
    }
    std::vector<float> offsets(4096, 0.0f);
    for (int i = 0; i < taps; ++i) {
      const double a = 2.399963229728653 * i, r = std::sqrt((i + 0.5) / taps);  // golden angle π(3 − √5)
      offsets[size_t(4 * i)] = float(r * std::cos(a));
      offsets[size_t(4 * i + 1)] = float(r * std::sin(a));
    }
    spiral_ = gpu::Buffer::with_data(k.gpu, offsets.data(), offsets.size() * sizeof(float),
                                     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, k.name("spiral"));
    const VkDescriptorType uniform = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    // At half resolution the gather reads the half-size images, in half-size pixels: a tile is 8x8 of them, and
    // radii are half as many pixels.
    // The sharp copy of a layered color has the output's format.
    const Format gathered = half_ ? Format::rgba16f : layered_color ? k.resource("dst").format : color_format;
    DofConstants g = u;
    if (half_) g.px_per_radian *= 0.5f, g.max_radius_px *= 0.5f;
    // The disc's tiles and, with a spiral, the spiral's: a pipeline each (shaders/dof_gather.comp).
    for (const bool spiral : {false, true}) {
      if (spiral && !spiral_taps_) break;
      std::vector<gpu::SpecConstant> gather_spec = g.spec();
      gather_spec.insert(gather_spec.end(), {{0, int32_t(half_ ? kTile / 2 : kTile)}, {3, spiral ? 1 : 0}, {4, taps}});
      std::optional<gpu::ComputeKernel>& kernel = spiral ? gather_spiral_ : gather_;
      kernel.emplace(k.gpu, shader_for("dof_gather", gathered),
                     std::vector<VkDescriptorType>{storage, storage, storage, storage, uniform, storage, list}, 0u,
                     gather_spec, k.name(spiral ? "gather spiral" : "gather"));
      kernel->bind_storage_image(0, k.image(half_ ? "half_color" : layered_color ? "sharp" : "color"));
      kernel->bind_storage_image(1, k.image("near_tiles"));
      kernel->bind_storage_image(2, k.image(half_ ? "half_dof" : "dst"));
      kernel->bind_storage_image(3, k.image(half_ ? "half_inv_distances" : "inv_distances"));
      kernel->bind_uniform_buffer(4, *spiral_);
      kernel->bind_storage_image(5, k.image("focus"));
      kernel->bind_storage_buffer(6, k.buffer("tile_list"));
    }
    tile_list_ = &k.buffer("tile_list");
    if (half_) {
      downsample_.emplace(k.gpu, shader_for("dof_half", color_format), std::vector<VkDescriptorType>(4, storage), 0u,
                          std::vector<gpu::SpecConstant>{}, k.name("half"));
      downsample_->bind_storage_image(0, k.image("color"));
      downsample_->bind_storage_image(1, k.image("inv_distances"));
      downsample_->bind_storage_image(2, k.image("half_color"));
      downsample_->bind_storage_image(3, k.image("half_inv_distances"));
      upsample_.emplace(k.gpu, shader_for("dof_upsample", color_format),
                        std::vector<VkDescriptorType>{sampled, storage, storage, storage, storage, storage}, 0u, spec,
                        k.name("upsample"));
      upsample_->bind_sampled_image(0, k.image("depth"), sampler_->handle());
      upsample_->bind_storage_image(1, k.image("color"));
      upsample_->bind_storage_image(2, k.image("half_dof"));
      upsample_->bind_storage_image(3, k.image("inv_distances"));
      upsample_->bind_storage_image(4, k.image("dst"));
      upsample_->bind_storage_image(5, k.image("focus"));
      half_size_ = k.resource("half_color").size;
    }
    size_ = size;
  }

  // The focus follows the frame's gaze (a normalised point of the eye's image) unless focus_mm fixes it.
  void update(FrameUpdate& f) override {
    // A layer set's squares follow the gaze: the block lists are sorted again, and the slot recorded again.
    if (depth_layers_ && depth_layers_->update(f.slot, f.inputs)) {
      depth_blocks_->update(f.slot, depth_layers_->push(f.slot));
      f.rerecord = true;
    }
    if (color_layers_ && color_layers_->update(f.slot, f.inputs)) f.rerecord = true;
    glm::dvec2 g = rest_gaze_px_;
    if (const auto& gaze = f.inputs.gaze[size_t(eye_index_)]; gaze && !fixed_focus_)
      g = {gaze->x * size_.width, gaze->y * size_.height};
    FrameBlock b{int32_t(std::min<long long>(f.submitted_before, 1 << 30)), smoothing_, {-1, -1}};
    if (!fixed_focus_) b.focus_px[0] = int32_t(std::floor(g.x)), b.focus_px[1] = int32_t(std::floor(g.y));
    frame_->write(f.slot, b);
  }

  void focus(const StepRecording& r) const {
    const TiledPush push = depth_push(r.slot);
    focus_->dispatch(r.cmd, 1, 1, depth_layers_ ? &push : nullptr, r.slot);
  }
  void tiles(const StepRecording& r) const {  // workgroups of 64x1 columns (shaders/dof_tiles.comp)
    if (depth_layers_) return depth_blocks_->dispatch(r.cmd, r.slot, depth_layers_->push(r.slot), tile_kernels_);
    const Extent c = columns_of(size_);
    tiles_->dispatch(r.cmd, groups(c.width, 64), c.height);
  }
  void reduce(const StepRecording& r) const {
    const Extent t = tiles_of(size_);
    reduce_->dispatch(r.cmd, groups(t.width, 8), groups(t.height, 8));
  }
  void dilate(const StepRecording& r) const {
    const Extent t = tiles_of(size_);
    dilate_->dispatch(r.cmd, groups(t.width, 8), groups(t.height, 8));
  }
  void copy(const StepRecording& r) const {
    if (color_layers_) return color_layers_->record(r.cmd, r.slot);
    if (!transfer_copy_) {
      copy_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8));
      return;
    }
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = region.srcSubresource;
    region.extent = {size_.width, size_.height, 1};
    vkCmdCopyImage(r.cmd, r.k.image("color").handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.k.image("dst").handle(),
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  }
  void distances(const StepRecording& r) const {
    const TiledPush push = depth_push(r.slot);
    distances_->dispatch_indirect(r.cmd, *tile_list_, list_bytes(size_), depth_layers_ ? &push : nullptr, r.slot);
  }
  void sharp(const StepRecording& r) const { sharp_->dispatch_indirect(r.cmd, *tile_list_, list_bytes(size_)); }
  void gather(const StepRecording& r) const { gather_->dispatch_indirect(r.cmd, *tile_list_, 0); }
  void gather_spiral(const StepRecording& r) const {
    gather_spiral_->dispatch_indirect(r.cmd, *tile_list_, 2 * list_bytes(size_));
  }
  void half(const StepRecording& r) const {
    downsample_->dispatch(r.cmd, groups(half_size_.width, 8), groups(half_size_.height, 8));
  }
  void upsample(const StepRecording& r) const {
    upsample_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8));
  }

 private:
  // The push constants of a layered depth shader dispatched by dof's own tile lists (no list of layer_tiles).
  TiledPush depth_push(int slot) const { return {depth_layers_ ? depth_layers_->push(slot) : LayerSetPush{}, 0, 0}; }

  Extent size_{}, half_size_{};
  bool half_ = false;
  std::optional<gpu::Sampler> sampler_;  // before the kernels whose descriptors name it
  bool spiral_taps_ = false;  // samples: spiral (a second gather, over the spiral's tiles)
  bool transfer_copy_ = false;  // the copy step is vkCmdCopyImage (copies_by_transfer)
  std::optional<gpu::ComputeKernel> focus_, tiles_, copy_, reduce_, dilate_, distances_, gather_, gather_spiral_, downsample_,
      upsample_, sharp_;
  // The inputs read as layers: the view depth's set and its classification blocks, the color's resolve.
  std::optional<LayerInput> depth_layers_;
  std::optional<LayerTiles> depth_blocks_;
  std::vector<std::unique_ptr<gpu::ComputeKernel>> tile_kernels_;  // by block list (layered depth)
  std::optional<LayerResolve> color_layers_;
  std::optional<gpu::Buffer> spiral_;
  std::optional<gpu::UniformRing> frame_;
  const gpu::Buffer* tile_list_ = nullptr;  // the graph's (scratch buffer "tile_list")
  float smoothing_ = 0;
  bool fixed_focus_ = false;
  glm::dvec2 rest_gaze_px_{0, 0};  // the `gaze` parameter, or the image centre
  int eye_index_ = 0;              // which gaze of the frame inputs: left (or mono) 0, right 1
};

}  // namespace

PassType dof_pass() {
  PassSchema s;
  s.type = "dof";
  s.summary = "Gather depth of field: circle of confusion from depth, in-focus tiles copied, occlusion-aware gather.";
  SlotSpec depth{"depth", Use::sampled_read, {Format::d32, Format::r32f},
                 "a d32 depth buffer (with depth_mapping, near_mm, far_mm) or r32f linear view depth in mm"};
  depth.same_size_as = "color";
  SlotSpec color{"color", Use::storage_read, color_formats(), "the sharp image"};
  for (SlotSpec* slot : {&color, &depth}) slot->reads_layers = true, slot->layers_if = layers_allowed;
  s.inputs = {color, depth};
  s.outputs = {{"dst", Use::storage_write, {Format::rgba16f, Format::rgba32f},
                "the image with depth of field (rgba16f, or rgba32f with output_format)"}};
  s.params = {
      {"pupil_mm", ParamType::number, "mm", 0, 20, ParamValue{4.0}, "", "pupil (aperture) diameter A (EE267: 4)"},
      {"focus_mm", ParamType::number, "mm", 1e-3, 1e12, std::nullopt, "the depth under the gaze point",
       "focus distance d_f"},
      {"gaze", ParamType::vec2, "px", -1e6, 1e6, std::nullopt, "the image centre", "where the viewer looks (focus)"},
      {"max_radius_px", ParamType::integer, "px", 0, 16, ParamValue{11LL}, "", "largest blur radius (EE267: 11)"},
      {"samples", ParamType::choice, "", 0, 0, ParamValue{std::string("disc")}, "",
       "disc: every pixel of the disc (EE267), spiral: `taps` taps on a golden-angle spiral", {"disc", "spiral"}},
      {"taps", ParamType::integer, "", 1, 1024, ParamValue{32LL}, "", "spiral taps"},
      {"distance", ParamType::choice, "", 0, 0, ParamValue{std::string("axial")}, "",
       "axial (view depth) or euclidean (along the pixel's ray)", {"axial", "euclidean"}},
      {"depth_mapping", ParamType::choice, "", 0, 0, ParamValue{std::string("reversed")}, "",
       "how a d32 depth buffer was written", optics::depth_mode_names()},
      {"near_mm", ParamType::number, "mm", 1e-6, 1e12, std::nullopt, "the scene camera's", "near plane of the depth buffer"},
      {"far_mm", ParamType::number, "mm", 1e-6, 1e15, std::nullopt, "the scene camera's", "far plane of the depth buffer"},
      {"focus_smoothing", ParamType::number, "", 0, 0.999, ParamValue{0.0}, "",
       "share of the previous frame's focus kept each frame (1/d_f smoothed exponentially; 0: none)"},
      {"half_res", ParamType::boolean, "", 0, 1, ParamValue{false}, "",
       "gather at half resolution (2x2 box, nearest distance), then upsample where out of focus"},
      eye_param("the eye whose frustum gives Euclidean distances"),
      target_param("the field the images cover, for Euclidean distances: the eye's viewport, or the distortion "
                   "render target (raster target: distortion)"),
      {"output_format", ParamType::choice, "", 0, 0, ParamValue{std::string("rgba16f")}, "",
       "format of dst; rgba32f keeps the float32 gather unrounded (the exact reference of `vrgraph tradeoff`)",
       {"rgba16f", "rgba32f"}},
      {"read_layers", ParamType::boolean, "", 0, 1, ParamValue{true}, "",
       "when color or depth is a foveated_raster output nothing else needs composited, read its layers directly "
       "(docs/foveation.md; not with half_res or an rgba32f output); false: read the composited image"},
      layer_tiles_param(),
  };
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    return OutputShape{dst_format(q.params), true, q.inputs.at("color").size, true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (q.lacks_profile()) errors.push_back("a dof pass needs a display profile ('display:') for its pixel size and distance");
    return errors;
  };
  s.scratch = [](const ShapeQuery& q) {
    const Extent size = q.inputs.at("color").size, t = tiles_of(size);
    std::vector<ScratchSpec> out{{"columns", {Format::r32f, columns_of(size)}}, {"tiles", {Format::r32f, t}},
                                 {"near_tiles", {Format::r32f, t}},   {"inv_distances", {Format::r32f, size}},
                                 {"focus", {Format::r32f, {1, 1}}, true}};
    if (q.inputs.at("color").layers) out.push_back({"sharp", {dst_format(q.params), size}});  // dof_sharp.comp
    ScratchSpec list{"tile_list", {}};
    list.buffer_bytes = tile_list_bytes(size);
    out.push_back(list);
    if (q.params.flag("half_res")) {
      const Extent h{groups(size.width, 2), groups(size.height, 2)};
      out.push_back({"half_color", {Format::rgba16f, h}});
      out.push_back({"half_inv_distances", {Format::r32f, h}});
      out.push_back({"half_dof", {Format::rgba16f, h}});
    }
    return out;
  };
  // What a frame in focus needs: the depth read once to classify the tiles, the color copied through (at half
  // resolution the upsample writes every pixel from the color instead). The gather's taps grow with the circles of
  // confusion, so they have no fixed floor. (A transfer copy, which is no shader, can run under this floor.)
  s.floor_bytes = [](const FloorQuery& q) {
    // With no pupil the circle of confusion is the constant 0 and the shaders read no depth at all.
    if (q.step == "tiles") return q.params.number("pupil_mm") > 0 ? double(q.bytes("depth")) : 0.0;
    if (q.step == "copy" || q.step == "upsample") return double(q.bytes("color") + q.bytes("dst"));
    return 0.0;
  };
  s.steps = [](const ShapeQuery& q) {
    // Each step records itself with the kernel member of its name.
    using Member = void (DofKernel::*)(const StepRecording&) const;
    auto step = [](std::string name, std::vector<StepUse> uses, Member m) {
      return StepSpec{std::move(name), std::move(uses), false, records<DofKernel>(m)};
    };
    const bool half = q.params.flag("half_res"), spiral = q.params.choice("samples") == "spiral";
    // A layer set is read by imageLoad, an image by sampled fetches.
    const Use depth_read = q.inputs.at("depth").layers ? Use::storage_read : Use::sampled_read;
    const bool layered_color = q.inputs.at("color").layers;
    std::vector<StepUse> tiles{{"depth", depth_read}, {"focus", Use::storage_read}, {"columns", Use::storage_write}};
    if (half) tiles.push_back({"inv_distances", Use::storage_write});
    std::vector<StepSpec> steps{
        step("focus", {{"depth", depth_read}, {"focus", Use::storage_read_write}}, &DofKernel::focus),
        step("tiles", tiles, &DofKernel::tiles),
        step("reduce", {{"columns", Use::storage_read}, {"tiles", Use::storage_write}, {"tile_list", Use::buffer_write}},
             &DofKernel::reduce),
        step("dilate", {{"tiles", Use::storage_read}, {"near_tiles", Use::storage_write},
                        {"tile_list", Use::buffer_read_write}}, &DofKernel::dilate)};
    if (!half) {
      const bool transfer = copies_by_transfer(q.inputs.at("color"), dst_format(q.params));
      steps.insert(steps.begin() + 2, step("copy", {{"color", transfer ? Use::transfer_read : Use::storage_read},
                                                    {"dst", transfer ? Use::transfer_write : Use::storage_write}},
                                           &DofKernel::copy));
      steps.push_back(step("distances", {{"depth", depth_read}, {"tile_list", Use::indirect_read},
                                         {"inv_distances", Use::storage_write}}, &DofKernel::distances));
      if (layered_color)
        steps.push_back(step("sharp", {{"dst", Use::storage_read}, {"tile_list", Use::indirect_read},
                                       {"sharp", Use::storage_write}}, &DofKernel::sharp));
    } else {
      steps.push_back(step("half", {{"color", Use::storage_read}, {"inv_distances", Use::storage_read},
                                    {"half_color", Use::storage_write}, {"half_inv_distances", Use::storage_write}},
                           &DofKernel::half));
    }
    // The gather reads the color and inverse distances at the resolution it works at, and writes there.
    const std::vector<StepUse> gather{{half ? "half_color" : layered_color ? "sharp" : "color", Use::storage_read},
                                      {"near_tiles", Use::storage_read},
                                      {half ? "half_inv_distances" : "inv_distances", Use::storage_read},
                                      {"focus", Use::storage_read},
                                      {"tile_list", Use::indirect_read},
                                      {half ? "half_dof" : "dst", Use::storage_write}};
    steps.push_back(step("gather", gather, &DofKernel::gather));
    if (spiral) steps.push_back(step("gather spiral", gather, &DofKernel::gather_spiral));
    if (!half) return steps;
    steps.push_back(step("upsample", {{"depth", Use::sampled_read}, {"color", Use::storage_read},
                                      {"half_dof", Use::storage_read}, {"inv_distances", Use::storage_read},
                                      {"focus", Use::storage_read}, {"dst", Use::storage_write}},
                         &DofKernel::upsample));
    return steps;
  };
  return {s, [] { return std::make_unique<DofKernel>(); }};
}

}  // namespace vrg::passes
