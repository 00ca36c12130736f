// `copy`: a plain compute copy. The reference cost of a full-screen compute pass: `vrgraph bench` times one beside
// every graph so results read as a ratio that machine noise cancels.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

class CopyKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    kernel_.emplace(k.gpu, shader_for("copy", k.resource("src").format),
                    std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                    0u, std::vector<gpu::SpecConstant>{}, k.name("copy"));
    kernel_->bind_storage_image(0, k.image("src"));
    kernel_->bind_storage_image(1, k.image("dst"));
    size_ = k.resource("dst").size;
  }
  void record(const StepRecording& r) const { kernel_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8)); }

 private:
  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
};

}  // namespace

PassType copy_pass() {
  PassSchema s;
  s.type = "copy";
  s.summary = "Plain compute copy, one texel per invocation (the reference cost of a full-screen pass).";
  s.inputs = {{"src", Use::storage_read, color_formats(), "the image to copy"}};
  s.outputs = {{"dst", Use::storage_write, color_formats(), "the copy (format of src unless declared)"}};
  s.output_shape = [](const ShapeQuery& q, const std::string&) { return like_input(q, "src"); };
  s.floor_bytes = [](const FloorQuery& q) { return double(q.bytes("src") + q.bytes("dst")); };
  s.record = records<CopyKernel>(&CopyKernel::record);
  return {s, [] { return std::make_unique<CopyKernel>(); }};
}

}  // namespace vrg::passes
