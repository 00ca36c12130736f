// `pattern`: built-in test images at a given size, in linear values. Useful for every pass's tests and demos.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

const std::vector<std::string> kKinds{"checkerboard", "grid", "gradient", "siemens_star", "noise"};

class PatternKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    for (size_t i = 0; i < kKinds.size(); ++i)
      if (kKinds[i] == p.choice("kind")) push_.kind = int32_t(i);
    push_.cell_px = int32_t(p.integer("cell_px"));
    push_.line_px = int32_t(p.integer("line_px"));
    push_.spokes = int32_t(p.integer("spokes"));
    push_.seed = uint32_t(p.integer("seed"));
    kernel_.emplace(k.gpu, "pattern", std::vector<VkDescriptorType>{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                    uint32_t(sizeof push_), std::vector<gpu::SpecConstant>{}, k.name("pattern"));
    kernel_->bind_storage_image(0, k.image("dst"));
    size_ = k.resource("dst").size;
  }
  void record(const StepRecording& r) const {
    kernel_->dispatch(r.cmd, groups(size_.width, 8), groups(size_.height, 8), &push_);
  }

 private:
  struct {
    int32_t kind, cell_px, line_px, spokes;
    uint32_t seed;
  } push_{};
  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
};

}  // namespace

PassType pattern_pass() {
  PassSchema s;
  s.type = "pattern";
  s.summary = "Built-in test image: checkerboard, grid, gradient, Siemens star or white noise (linear values).";
  s.outputs = {{"dst", Use::storage_write, color_formats(), "the pattern (rgba16f unless declared)"}};
  s.params = {
      {"kind", ParamType::choice, "", 0, 0, ParamValue{std::string("checkerboard")}, "", "which pattern", kKinds},
      {"size", ParamType::ivec2, "px", 1, 16384, ParamValue{Vec2{1920, 1080}}, "",
       "image size (a size declared under 'resources' wins)"},
      {"cell_px", ParamType::integer, "px", 1, 16384, ParamValue{64LL}, "", "checkerboard cell and grid spacing"},
      {"line_px", ParamType::integer, "px", 1, 1024, ParamValue{2LL}, "", "grid line width"},
      {"spokes", ParamType::integer, "", 1, 1024, ParamValue{36LL}, "", "Siemens star: black/white spoke pairs"},
      {"seed", ParamType::integer, "", 0, 4294967295.0, ParamValue{1LL}, "", "noise: random seed"},
  };
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    const Vec2 size = q.params.vec2("size");
    return OutputShape{Format::rgba16f, false, Extent{uint32_t(size[0]), uint32_t(size[1])}, false};
  };
  s.record = records<PatternKernel>(&PatternKernel::record);
  return {s, [] { return std::make_unique<PatternKernel>(); }};
}

}  // namespace vrg::passes
