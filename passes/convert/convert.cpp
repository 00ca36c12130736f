// `convert`: format conversion (for example rgba16f to rgba8 for a preview or a panel). One channel to four
// replicates it to gray with alpha 1; four to one keeps red. As the display step of a panel without a lens it can
// read a foveated layer set in place of its composite (docs/foveation.md, "Reading the layers"), so a foveated
// frame for a desktop panel needs no full-resolution composite (passes/foveated_raster/layer_resolve.hpp).
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/layer_resolve.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

class ConvertKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const Format src = k.resource("src").format;
    std::vector<gpu::SpecConstant> spec{{0, format_channels(src) == 1 ? 1 : 0}, {1, k.pass.params.flag("clamp") ? 1 : 0}};
    size_ = k.resource("dst").size;
    if (k.layers_producer("src")) {
      layered_.emplace(k, "src", k.image("dst"), std::move(spec));
      return;
    }
    kernel_.emplace(k.gpu, shader_for("convert", src),
                    std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, 0,
                    spec, k.name("convert"));
    kernel_->bind_storage_image(0, k.image("src"));
    kernel_->bind_storage_image(1, k.image("dst"));
  }
  // A layer set's squares follow the gaze: the tile lists are sorted again, and the slot recorded again.
  void update(FrameUpdate& u) override {
    if (layered_ && layered_->update(u.slot, u.inputs)) u.rerecord = true;
  }
  void record(const StepRecording& r) const {
    if (layered_) return layered_->record(r.cmd, r.slot);
    kernel_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8));
  }

 private:
  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
  std::optional<LayerResolve> layered_;  // src read as layers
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
               "display step, docs/foveation.md); false: read the composited image"},
              layer_tiles_param()};
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    OutputShape o = like_input(q, "src");
    o.format = Format::rgba8;
    return o;
  };
  s.record = records<ConvertKernel>(&ConvertKernel::record);
  return {s, [] { return std::make_unique<ConvertKernel>(); }};
}

}  // namespace vrg::passes
