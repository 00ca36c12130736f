// `convert`: format conversion (for example rgba16f to rgba8 for a preview or a panel). One channel to four
// replicates it to gray with alpha 1; four to one keeps red. As the display step of a panel without a lens it can
// read a foveated layer set in place of its composite (docs/foveation.md, "Reading the layers"), so a foveated
// frame for a desktop panel needs no full-resolution composite: the same tile lists as the distortion's
// (passes/foveated_raster/layer_tiles.hpp), each tile sampling the set at its own pixel centres.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/layer_input.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "passes/foveated_raster/layer_tiles.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

class ConvertKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const Format src = k.resource("src").format;
    const std::vector<gpu::SpecConstant> spec{{0, format_channels(src) == 1 ? 1 : 0},
                                              {1, k.pass.params.flag("clamp") ? 1 : 0}};
    size_ = k.resource("dst").size;
    if (k.layers_producer("src")) return prepare_layered(k, src, spec);
    kernel_.emplace(k.gpu, shader_for("convert", src),
                    std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, 0,
                    spec, k.name("convert"));
    kernel_->bind_storage_image(0, k.image("src"));
    kernel_->bind_storage_image(1, k.image("dst"));
  }
  // A layer set's squares follow the gaze: the tile lists are sorted again, and the slot recorded again.
  void update(FrameUpdate& u) override {
    if (layers_ && layers_->update(u.slot, u.inputs)) {
      u.rerecord = true;
      tiles_->update(u.slot, layers_->push(u.slot), false);
    }
  }
  void record(const StepRecording& r) const {
    if (tiles_)
      return tiles_->dispatch(r.cmd, r.slot, layers_->push(r.slot), layered_,
                              [this](int layer) { return rows(layer) ? kLayerTile : 1u; });
    kernel_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8));
  }

 private:
  // The layers at bindings 2-5, the tile lists at 6 (binding 0, the composite's, is not in the layered shader; it
  // holds the finest layer so that every binding of the layout has an image).
  void prepare_layered(const KernelContext& k, Format format, std::vector<gpu::SpecConstant> spec) {
    layers_.emplace(k, "src");
    const size_t n = k.layers("src").size();
    // The samples are the pixel centres themselves, so the tiles' boxes need no margin: a tile reads one layer
    // alone when all its samples weigh that layer fully (a bilinear footprint past the square is clamped to it).
    tiles_.emplace(k.gpu, k.slots, pixel_tile_boxes(size_, 0.0), groups(size_.width, kLayerTile), n,
                   layers_->blend_px(), size_, k.name("tiles"));
    for (int s = 0; s < k.slots; ++s) tiles_->update(s, layers_->push(s), false);
    for (const gpu::SpecConstant& c : layers_->spec()) spec.push_back(c);
    std::vector<VkDescriptorType> bindings(6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    bindings.push_back(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    layered_ = list_kernels(k.gpu, shader_for("convert_layered", format), bindings, spec, int(n) - 1, k.name("convert"),
                            [&](gpu::ComputeKernel& kernel) {
                              kernel.bind_storage_image(0, layers_->image(0));
                              kernel.bind_storage_image(1, k.image("dst"));
                              for (uint32_t i = 0; i < kMaxLayers; ++i) kernel.bind_storage_image(2 + i, layers_->image(i));
                              kernel.bind_storage_buffer(6, tiles_->buffer());
                            },
                            [&](int layer) { return row_spec(layer); });
  }

  // A list of tiles that read one coarse layer alone writes rows from a window of its texels (shaders/convert.comp,
  // ROW_WINDOW; upsample_window), 8 tiles per workgroup. Every other list: one pixel per invocation, a tile per
  // workgroup.
  bool rows(int layer) const { return layer >= 0 && !(layer == 0 && layers_->fovea_full()); }
  std::vector<gpu::SpecConstant> row_spec(int layer) const {
    if (!rows(layer)) return {{46, 0}};
    return {{46, upsample_window(layers_->rest_plan().layers[size_t(layer)].sampling_factor)}};
  }

  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
  std::optional<LayerInput> layers_;
  std::optional<LayerTiles> tiles_;
  std::vector<std::unique_ptr<gpu::ComputeKernel>> layered_;
};

}  // namespace

PassType convert_pass() {
  PassSchema s;
  s.type = "convert";
  s.summary = "Format conversion between color formats (rgba8 output clamps and rounds).";
  s.inputs = {{"src", Use::storage_read, color_formats(), "the image to convert"}};
  s.inputs[0].reads_layers = true;
  s.outputs = {{"dst", Use::storage_write, color_formats(), "the converted image (rgba8 unless declared)"}};
  s.params = {{"clamp", ParamType::boolean, "", 0, 1, ParamValue{false}, "", "clamp values to [0, 1] first"},
              {"read_layers", ParamType::boolean, "", 0, 1, ParamValue{true}, "",
               "when src is a foveated_raster output nothing else needs composited: read its layers directly (the "
               "display step, docs/foveation.md); false: read the composited image"}};
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    OutputShape o = like_input(q, "src");
    o.format = Format::rgba8;
    return o;
  };
  s.record = records<ConvertKernel>(&ConvertKernel::record);
  return {s, [] { return std::make_unique<ConvertKernel>(); }};
}

}  // namespace vrg::passes
