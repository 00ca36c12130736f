// `convert`: format conversion (for example rgba16f to rgba8 for a preview). One channel to four replicates it
// to gray with alpha 1; four to one keeps red.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

class ConvertKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const Format src = k.resource("src").format;
    push_ = {format_channels(src) == 1 ? 1 : 0, k.pass.params.flag("clamp") ? 1 : 0};
    kernel_.emplace(k.gpu, shader_for("convert", src),
                    std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                    uint32_t(sizeof push_), std::vector<gpu::SpecConstant>{}, k.name("convert"));
    kernel_->bind_storage_image(0, k.image("src"));
    kernel_->bind_storage_image(1, k.image("dst"));
    size_ = k.resource("dst").size;
  }
  void record(const StepRecording& r) const {
    kernel_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8), &push_);
  }

 private:
  struct {
    int32_t single_channel_src, clamp01;
  } push_{};
  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
};

}  // namespace

PassType convert_pass() {
  PassSchema s;
  s.type = "convert";
  s.summary = "Format conversion between color formats (rgba8 output clamps and rounds).";
  s.inputs = {{"src", Use::storage_read, color_formats(), "the image to convert"}};
  s.outputs = {{"dst", Use::storage_write, color_formats(), "the converted image (rgba8 unless declared)"}};
  s.params = {{"clamp", ParamType::boolean, "", 0, 1, ParamValue{false}, "", "clamp values to [0, 1] first"}};
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    OutputShape o = like_input(q, "src");
    o.format = Format::rgba8;
    return o;
  };
  s.record = records<ConvertKernel>(&ConvertKernel::record);
  return {s, [] { return std::make_unique<ConvertKernel>(); }};
}

}  // namespace vrg::passes
