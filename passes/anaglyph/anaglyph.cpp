// `anaglyph`: merges a left and a right eye image into one red-cyan image (docs/anaglyph.md), in linear RGB,
// clamped to [0, 1]. The matrices are engine/optics's; this pass makes them specialization constants.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/anaglyph.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;


class AnaglyphKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const optics::AnaglyphMatrices m =
        optics::anaglyph_matrices(optics::parse_anaglyph_method(k.pass.params.choice("method")));
    // shaders/anaglyph.comp: the left matrix's rows at ids 0-8, the right's at 9-17.
    std::vector<gpu::SpecConstant> spec;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        spec.push_back(gpu::SpecConstant::of_float(uint32_t(3 * i + j), float(m.left[size_t(i)][size_t(j)])));
        spec.push_back(gpu::SpecConstant::of_float(uint32_t(9 + 3 * i + j), float(m.right[size_t(i)][size_t(j)])));
      }
    // Both eyes have one format (the schema checks it), so one shader variant reads both.
    kernel_.emplace(k.gpu, shader_for("anaglyph", k.resource("left").format),
                    std::vector<VkDescriptorType>(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE), 0u, spec, k.name("anaglyph"));
    kernel_->bind_storage_image(0, k.image("left"));
    kernel_->bind_storage_image(1, k.image("right"));
    kernel_->bind_storage_image(2, k.image("dst"));
    size_ = k.resource("dst").size;
  }
  void record(const StepRecording& r) const { kernel_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8)); }

 private:
  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
};

}  // namespace

PassType anaglyph_pass() {
  PassSchema s;
  s.type = "anaglyph";
  s.summary = "Red-cyan anaglyph of a left and a right eye image (linear RGB, clamped to [0, 1]).";
  SlotSpec right{"right", Use::storage_read, rgba_formats(), "the right eye's image (same size and format as left)"};
  right.same_size_as = "left";
  s.inputs = {{"left", Use::storage_read, rgba_formats(), "the left eye's image"}, right};
  s.outputs = {{"dst", Use::storage_write, rgba_formats(), "the anaglyph (format of left unless declared)"}};
  s.params = {{"method", ParamType::choice, "", 0, 0, ParamValue{std::string("dubois")}, "",
               "gray (EE267), color, half_color, or dubois (least-squares red-cyan)", optics::anaglyph_method_names()}};
  s.output_shape = [](const ShapeQuery& q, const std::string&) { return like_input(q, "left"); };
  s.check = [](const ShapeQuery& q) { return same_format(q, "left", "right"); };
  // Two reads and a write per pixel: 1.5 copies.
  s.floor_bytes = [](const FloorQuery& q) { return double(q.bytes("left") + q.bytes("right") + q.bytes("dst")); };
  s.record = records<AnaglyphKernel>(&AnaglyphKernel::record);
  return {s, [] { return std::make_unique<AnaglyphKernel>(); }};
}

}  // namespace vrg::passes
