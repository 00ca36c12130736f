// `gaussian`: separable Gaussian blur, clamp-to-edge, any color format.
//
// Two steps through a float scratch image (so the only rounding to the output format is the final store):
// horizontal src -> scratch, vertical scratch -> dst. Each step uses the register-blocked shader (BLOCK outputs per
// invocation, radius and block as specialization constants) up to radius 32, and a per-pixel loop above that.
#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/gaussian.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

constexpr int kMaxBlockedRadius = 32;
constexpr int kMaxRadius = 4095;  // the weights buffer holds 4096 taps
constexpr int kBlock = 4;         // BLOCK in shaders/gaussian_blocked.comp

int radius_of(const ParamSet& p) {
  return p.has("radius") ? int(p.integer("radius")) : optics::default_gaussian_radius(p.number("sigma"));
}

class GaussianKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    radius_ = radius_of(p);
    const std::vector<double> w = optics::gaussian_half_kernel(p.number("sigma"), radius_);
    weights_.emplace(k.gpu, 1024 * 16, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, k.name("weights"));
    const bool blocked = radius_ <= kMaxBlockedRadius;
    std::vector<float> packed(4096, 0.0f);
    if (blocked) {
      // The blocked shader reads tap[t] = w(|t - radius|) from the x of vec4 t, t = 0..2·radius.
      for (int t = 0; t <= 2 * radius_; ++t) packed[size_t(4 * t)] = float(w[size_t(std::abs(t - radius_))]);
    } else {
      for (size_t d = 0; d < w.size(); ++d) packed[d] = float(w[d]);
    }
    std::memcpy(weights_->mapped(), packed.data(), packed.size() * sizeof(float));

    const std::string kind = blocked ? "gaussian_blocked" : "gaussian_generic";
    const std::vector<VkDescriptorType> bindings{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                                 VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER};
    std::vector<gpu::SpecConstant> spec;
    if (blocked) spec = {{0, radius_}};
    const uint32_t push = blocked ? 0 : sizeof(int32_t);
    const Format src = k.resource("src").format, tmp = k.resource("tmp").format;
    horizontal_.emplace(k.gpu, shader_for(kind + "_x", src), bindings, push, spec, k.name("horizontal"));
    vertical_.emplace(k.gpu, shader_for(kind + "_y", tmp), bindings, push, spec, k.name("vertical"));
    horizontal_->bind_storage_image(0, k.image("src"));
    horizontal_->bind_storage_image(1, k.image("tmp"));
    horizontal_->bind_uniform_buffer(2, *weights_);
    vertical_->bind_storage_image(0, k.image("tmp"));
    vertical_->bind_storage_image(1, k.image("dst"));
    vertical_->bind_uniform_buffer(2, *weights_);
    size_ = k.resource("dst").size;
    blocked_ = blocked;
  }

  void record(const KernelContext&, VkCommandBuffer cmd, int step) override {
    const int32_t push = radius_;
    const uint32_t per = blocked_ ? uint32_t(kBlock) : 1u;
    if (step == 0)
      horizontal_->dispatch(cmd, groups(groups(size_.width, per), 8), groups(size_.height, 8), blocked_ ? nullptr : &push);
    else
      vertical_->dispatch(cmd, groups(size_.width, 8), groups(groups(size_.height, per), 8), blocked_ ? nullptr : &push);
  }

 private:
  int radius_ = 0;
  bool blocked_ = true;
  Extent size_{};
  std::optional<gpu::Buffer> weights_;
  std::optional<gpu::ComputeKernel> horizontal_, vertical_;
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
      {"radius", ParamType::integer, "px", 0, kMaxRadius, std::nullopt, "ceil(3·sigma)",
       "taps on each side of the centre; the kernel is renormalised over them"},
  };
  s.output_shape = [](const ShapeQuery& q, const std::string&) { return like_input(q, "src"); };
  s.scratch = [](const ShapeQuery& q) {
    const ImageShape& src = q.inputs.at("src");
    return std::vector<ScratchSpec>{{"tmp", {float_format(src.format), src.size}}};
  };
  s.steps = [](const ShapeQuery&) {
    return std::vector<StepSpec>{{"horizontal", {{"src", Use::storage_read}, {"tmp", Use::storage_write}}},
                                 {"vertical", {{"tmp", Use::storage_read}, {"dst", Use::storage_write}}}};
  };
  return {s, [] { return std::make_unique<GaussianKernel>(); }};
}

}  // namespace vrg::passes
