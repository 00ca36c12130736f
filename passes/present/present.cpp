// `present` (internal): the conversion the compiler inserts when a graph output goes into an image the caller owns
// that the producing pass cannot write directly (docs/live.md, "Imported images"): another format (a swapchain's
// 8-bit BGRA sRGB), no storage usage, or a different image each frame. One full-screen triangle into the frame's
// image as a color attachment; the image is fitted with its aspect kept, so a window of any size shows it.
#include <algorithm>
#include <memory>
#include <optional>

#include "gpu/formats.hpp"
#include "gpu/graphics_pipeline.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

struct PresentPush {  // shaders/present.frag
  float offset[2];
  float scale[2];
  int32_t exact;
};

class PresentKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const Format target = k.resource("dst").format;
    sampler_.emplace(k.gpu, k.name("source sampler"));
    gpu::GraphicsPipelineDesc d;
    d.vertex_shader = "present_vert";
    d.fragment_shader = "present_frag";
    d.color_formats = {gpu::to_vk_format(target)};
    d.bindings = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER};
    d.push_constant_bytes = sizeof(PresentPush);
    // An 8-bit UNORM target is shown as sRGB: encode in the shader; an _SRGB one encodes in hardware.
    const bool encode = target == Format::rgba8 || target == Format::bgra8;
    d.spec = {{0, encode ? 1 : 0}};
    pipeline_.emplace(k.gpu, d, k.name("present"));
    pipeline_->bind_sampled_image(0, k.image("src"), sampler_->handle());
  }

  void record(const StepRecording& r) const {
    const gpu::Image& dst = r.k.image("dst");  // the frame's image
    const Extent src = r.k.resource("src").size, out = dst.extent();
    const double scale = std::max(double(src.width) / out.width, double(src.height) / out.height);
    PresentPush push{{float((out.width - src.width / scale) / 2), float((out.height - src.height / scale) / 2)},
                     {float(scale), float(scale)},
                     src == out ? 1 : 0};
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = dst.view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the triangle covers every pixel
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    pipeline_->begin(r.cmd, out.width, out.height, 1, &color, nullptr, r.slot);
    pipeline_->push(r.cmd, &push);
    vkCmdDraw(r.cmd, 3, 1, 0, 0);
    vkCmdEndRendering(r.cmd);
  }

 private:
  std::optional<gpu::Sampler> sampler_;  // before the pipeline whose descriptors name it
  std::optional<gpu::GraphicsPipeline> pipeline_;
};

}  // namespace

PassType present_pass() {
  PassSchema s;
  s.type = "present";
  s.summary = "Conversion into an image the caller owns (inserted by the compiler).";
  s.kind = PassKind::raster;
  s.internal = true;
  s.inputs = {{"src", Use::sampled_read, rgba_formats(), "the graph's image"}};
  s.outputs = {{"dst", Use::color_attachment,
                {Format::rgba8, Format::rgba16f, Format::bgra8, Format::bgra8_srgb, Format::rgba8_srgb},
                "the caller's image"}};
  s.output_shape = [](const ShapeQuery& q, const std::string&) { return like_input(q, "src"); };
  s.record = records<PresentKernel>(&PresentKernel::record);
  return {s, [] { return std::make_unique<PresentKernel>(); }};
}

}  // namespace vrg::passes
