// `foveate`: foveation as a post-process (EE267 style, docs/foveation.md). The layers of the same plan as
// foveated_raster are made from the finished image instead of rendered: for each peripheral layer, its square of
// the source is box-downsampled to the layer's resolution and blurred there; then the layers are composited like
// foveated_raster's, outermost first, and the fovea is copied from the source exactly. Work follows need: each
// layer costs its own square at its own resolution, so the pass gets cheaper as m grows.
//
// Blur criterion (kernel: gaussian): a layer sampled s times more coarsely than the display resolves s·ω*, a
// frequency of 1/(2s) cycles per display pixel, which is 0.5 cycles per layer texel; the Gaussian is chosen so
// its response exp(−2π²σ²f²) is one half there: σ = sqrt(ln 2 / 2)/(π·0.5) = 0.375 texels, on top of the box
// filter of the downsample. With the fixed split the layer's own blur radius (lecture 4) is used as σ in display
// pixels, divided by s. kernel: ee267 uses the binomial kernels [1 4 6 4 1]/16 (first peripheral layer) and
// [1 8 28 56 70 56 28 8 1]/256 (the others) at the layer's resolution.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/gaussian.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/composite.hpp"
#include "passes/gaussian/separable_blur.hpp"
#include "passes/foveated_raster/layers.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

std::string layer_name(size_t i) { return "layer" + std::to_string(i); }
std::string temp_name(size_t i) { return "layer" + std::to_string(i) + "_blur"; }

// The blur of peripheral layer i (1-based among layers), as w(0..radius) in layer texels.
std::vector<double> layer_kernel(const ParamSet& p, const optics::LayerPlan& l, size_t i) {
  if (p.choice("kernel") == "ee267") return optics::binomial_half_kernel(i == 1 ? 2 : 4);
  double sigma = optics::gaussian_sigma_for_half_response(0.5);
  if (l.blur_radius_px > 0) sigma = l.blur_radius_px / l.sampling_factor;  // fixed split (lecture 4)
  return optics::gaussian_half_kernel(sigma, std::min(optics::default_gaussian_radius(sigma), SeparableBlur::kMaxBlockedRadius));
}

class FoveateKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    const Extent display = k.resource("src").size;
    plan_ = foveated_layers(p, *k.plan.display_profile, display);
    const Format src = k.resource("src").format;
    const size_t n = plan_.layers.size();
    const std::vector<VkDescriptorType> two(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    for (size_t i = 1; i < n; ++i) {
      const optics::LayerPlan& l = plan_.layers[i];
      Layer L;
      L.rect = {l.x0, l.y0, l.x1, l.y1};
      L.size = l.render_px;
      L.downsample = std::make_unique<gpu::ComputeKernel>(k.gpu, shader_for("foveate_downsample", src), two,
                                                          uint32_t(sizeof L.rect), std::vector<gpu::SpecConstant>{},
                                                          k.name("downsample " + layer_name(i)));
      L.downsample->bind_storage_image(0, k.image("src"));
      L.downsample->bind_storage_image(1, k.image(layer_name(i)));
      L.blur = std::make_unique<SeparableBlur>(k, layer_kernel(p, l, i), layer_name(i), temp_name(i), layer_name(i),
                                               " " + layer_name(i));
      layers_.push_back(std::move(L));
    }
    // The fovea (layer 0) is the source itself, read one texel per pixel.
    composite_.emplace(k, plan_, p.number("blend_px"),
                       [](size_t i) { return i == 0 ? std::string("src") : layer_name(i); },
                       [](size_t i) { return i == 0; });
  }

  // Peripheral layer i (1-based: layer0 is the fovea, the source itself).
  void downsample(const StepRecording& r, size_t i) const {
    const Layer& L = layers_[i - 1];
    L.downsample->dispatch(r.cmd, groups(L.size.width, 8), groups(L.size.height, 8), L.rect.data());
  }
  void blur(const StepRecording& r, size_t i, int axis) const {
    const Layer& L = layers_[i - 1];
    L.blur->record(r.cmd, axis, L.size);
  }
  void composite(const StepRecording& r, size_t c) const { composite_->record(r.cmd, c, r.slot); }
  void composite_copy(const StepRecording& r) const { composite_->record_copy(r.cmd, r.slot); }

 private:
  struct Layer {
    std::array<int32_t, 4> rect{};
    Extent size{};
    std::unique_ptr<gpu::ComputeKernel> downsample;
    std::unique_ptr<SeparableBlur> blur;  // its own blur radius: in place through the layer's temporary
  };
  optics::FoveationPlan plan_;
  std::vector<Layer> layers_;
  std::optional<LayerComposite> composite_;
};

}  // namespace

PassType foveate_pass() {
  PassSchema s;
  s.type = "foveate";
  s.summary = "Foveation as a post-process: peripheral layers downsampled and blurred from the image, then composited.";
  s.inputs = {{"src", Use::storage_read, color_formats(), "the full-resolution image (one eye)"}};
  s.outputs = {{"dst", Use::storage_write, {Format::rgba16f}, "the foveated image, rgba16f"}};
  s.params = foveation_params();
  s.params.push_back({"kernel", ParamType::choice, "", 0, 0, ParamValue{std::string("gaussian")}, "",
                      "gaussian (half response at the layer's resolvable frequency) or ee267 (binomial kernels)",
                      {"gaussian", "ee267"}});
  for (const ParamSpec& c : composite_params()) s.params.push_back(c);
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    return OutputShape{Format::rgba16f, true, q.inputs.at("src").size, true};
  };
  s.check = [](const ShapeQuery& q) { return plan_errors(q, q.inputs.at("src").size, "foveate"); };
  s.scratch = [](const ShapeQuery& q) {
    std::vector<ScratchSpec> out;
    if (const auto plan = plan_if_valid(q, q.inputs.at("src").size))
      for (size_t i = 1; i < plan->layers.size(); ++i) {
        out.push_back({layer_name(i), {Format::rgba16f, plan->layers[i].render_px}});
        out.push_back({temp_name(i), {Format::rgba16f, plan->layers[i].render_px}});
      }
    return out;
  };
  s.steps = [](const ShapeQuery& q) {
    std::vector<StepSpec> steps;
    const auto plan = plan_if_valid(q, q.inputs.at("src").size);
    const size_t n = plan ? plan->layers.size() : 0;
    using K = FoveateKernel;
    for (size_t i = 1; i < n; ++i) {
      steps.push_back({"downsample " + layer_name(i), {{"src", Use::storage_read}, {layer_name(i), Use::storage_write}},
                       false, records<K>([i](K& k, const StepRecording& r) { k.downsample(r, i); })});
      steps.push_back({"blur x " + layer_name(i), {{layer_name(i), Use::storage_read}, {temp_name(i), Use::storage_write}},
                       false, records<K>([i](K& k, const StepRecording& r) { k.blur(r, i, 0); })});
      steps.push_back({"blur y " + layer_name(i), {{temp_name(i), Use::storage_read}, {layer_name(i), Use::storage_write}},
                       false, records<K>([i](K& k, const StepRecording& r) { k.blur(r, i, 1); })});
    }
    // The fovea is the source itself: its interior is copied by transfer where the source is rgba16f too.
    const auto src = q.inputs.find("src");
    const bool copy = n > 0 && src != q.inputs.end() && composites_by_copy(true, src->second.format, Format::rgba16f);
    add_composite_steps(steps, n, [](size_t i) { return i == 0 ? std::string("src") : layer_name(i); },
                        [](size_t c) { return records<K>([c](K& k, const StepRecording& r) { k.composite(r, c); }); },
                        "dst", "composite",
                        copy ? records<K>([](K& k, const StepRecording& r) { k.composite_copy(r); }) : StepRecordFn{});
    return steps;
  };
  return {s, [] { return std::make_unique<FoveateKernel>(); }};
}

}  // namespace vrg::passes
