// `gaussian`: separable Gaussian blur, clamp-to-edge, any color format.
//
// Two steps (SeparableBlur) through a float scratch image, so the only rounding to the output format is the final
// store: horizontal src -> scratch, vertical scratch -> dst. Each step uses the register-blocked shader (BLOCK
// outputs per invocation, radius and block as specialization constants) up to radius 32, and a per-pixel loop above.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/gaussian.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/gaussian/separable_blur.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

int radius_of(const ParamSet& p) {
  return p.has("radius") ? int(p.integer("radius")) : optics::default_gaussian_radius(p.number("sigma"));
}

class GaussianKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    blur_.emplace(k, optics::gaussian_half_kernel(p.number("sigma"), radius_of(p)), "src", "tmp", "dst", "");
    size_ = k.resource("dst").size;
  }

  void record(const StepRecording& r, int axis) const { blur_->record(r.cmd, axis, size_); }

 private:
  Extent size_{};
  std::optional<SeparableBlur> blur_;
};

}  // namespace

PassType gaussian_pass() {
  PassSchema s;
  s.type = "gaussian";
  s.summary = "Separable Gaussian blur with clamp-to-edge addressing, any color format.";
  s.inputs = {{"src", Use::storage_read, color_formats(), "the image to blur"}};
  s.outputs = {{"dst", Use::storage_write, color_formats(), "the blurred image (size of src; format of src unless declared)"}};
  s.params = {
      {"sigma", ParamType::number, "px", 0, 1000, ParamValue{3.0}, "", "standard deviation; 0 is the identity"},
      {"radius", ParamType::integer, "px", 0, SeparableBlur::kMaxRadius, std::nullopt, "ceil(3·sigma)",
       "taps on each side of the centre; the kernel is renormalised over them"},
  };
  s.output_shape = [](const ShapeQuery& q, const std::string&) { return like_input(q, "src"); };
  s.scratch = [](const ShapeQuery& q) {
    const ImageShape& src = q.inputs.at("src");
    return std::vector<ScratchSpec>{{"tmp", {float_format(src.format), src.size}}};
  };
  // Each pass reads its source once and writes once (the taps of a row are the texels of the row: a pass whose
  // loads were cached would touch each once), through the float32 scratch image: 3 copies of rgba16f in all.
  s.floor_bytes = [](const FloorQuery& q) {
    return q.step == "horizontal" ? double(q.bytes("src") + q.bytes("tmp")) : double(q.bytes("tmp") + q.bytes("dst"));
  };
  s.steps = [](const ShapeQuery&) {
    auto axis = [](int a) {
      return records<GaussianKernel>([a](GaussianKernel& k, const StepRecording& r) { k.record(r, a); });
    };
    return std::vector<StepSpec>{{"horizontal", {{"src", Use::storage_read}, {"tmp", Use::storage_write}}, false, axis(0)},
                                 {"vertical", {{"tmp", Use::storage_read}, {"dst", Use::storage_write}}, false, axis(1)}};
  };
  return {s, [] { return std::make_unique<GaussianKernel>(); }};
}

}  // namespace vrg::passes
