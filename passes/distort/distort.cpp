// `distort`: the headset panel image (REFERENCE.md section 5). Both eyes side by side, each pre-warped with the
// barrel distortion that cancels its lens, per color channel for lateral chromatic aberration, black outside the
// rendered field. The model and its coefficients come from the display profile (`--set display.distortion.*`
// overrides them); the formulas are engine/optics/distortion's, the shader only evaluates them per pixel.
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "optics/stereo.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

const std::vector<Format> kRgba{Format::rgba8, Format::rgba16f, Format::rgba32f};

struct DistortPush {  // shaders/distort.comp
  float k[4];
  float channel_scale[4];
  float centre_left_px[2];
  float centre_right_px[2];
  float px_to_r;
  int32_t model;
};

class DistortKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const optics::DisplayProfile& profile = *k.plan.display_profile;
    const optics::LensWarp w = optics::lens_warp(profile);
    DistortPush& u = push_;
    u.model = int32_t(w.model);
    for (size_t i = 0; i < 4; ++i) u.k[i] = i < w.k.size() ? float(w.k[i]) : 0.0f;
    for (size_t c = 0; c < 3; ++c) u.channel_scale[c] = float(w.channel_scale[c]);
    const Extent eye = k.resource("left").size;
    const glm::dvec2 cl = optics::lens_center_uv(profile, optics::Eye::left);
    const glm::dvec2 cr = optics::lens_center_uv(profile, optics::Eye::right);
    u.centre_left_px[0] = float(cl.x * eye.width), u.centre_left_px[1] = float(cl.y * eye.height);
    u.centre_right_px[0] = float(cr.x * eye.width), u.centre_right_px[1] = float(cr.y * eye.height);
    // One rendered pixel per panel pixel: a panel pixel is width_mm / width_px wide, the model's unit is its
    // radius scale in mm.
    const double panel_pitch_mm = profile.width_mm / (2.0 * eye.width);
    u.px_to_r = float(panel_pitch_mm / w.radius_scale_mm);
    kernel_.emplace(k.gpu, shader_for("distort", k.resource("left").format),
                    std::vector<VkDescriptorType>(3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE), uint32_t(sizeof u),
                    std::vector<gpu::SpecConstant>{}, k.name("distort"));
    kernel_->bind_storage_image(0, k.image("left"));
    kernel_->bind_storage_image(1, k.image("right"));
    kernel_->bind_storage_image(2, k.image("dst"));
    size_ = k.resource("dst").size;
  }
  void record(const KernelContext&, VkCommandBuffer cmd, int) override {
    kernel_->dispatch(cmd, groups(size_.width, 8), groups(size_.height, 8), &push_);
  }

 private:
  DistortPush push_{};
  Extent size_{};
  std::optional<gpu::ComputeKernel> kernel_;
};

}  // namespace

PassType distort_pass() {
  PassSchema s;
  s.type = "distort";
  s.summary = "Headset panel image: both eyes side by side, barrel pre-warped per channel around each lens centre.";
  SlotSpec right{"right", Use::storage_read, kRgba, "the right eye's image (size and format of left)"};
  right.same_size_as = "left";
  s.inputs = {{"left", Use::storage_read, kRgba, "the left eye's image, one pixel per panel pixel"}, right};
  s.outputs = {{"dst", Use::storage_write, {Format::rgba16f}, "the panel image: twice the eye width, rgba16f"}};
  s.params = {{"method", ParamType::choice, "", 0, 0, ParamValue{std::string("analytic")}, "",
               "analytic: the model evaluated per pixel", {"analytic"}}};
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    const Extent e = q.inputs.at("left").size;
    return OutputShape{Format::rgba16f, true, Extent{2 * e.width, e.height}, true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (!q.profile) errors.push_back("a distort pass needs a headset profile ('display:')");
    else if (q.inputs.at("left").format != q.inputs.at("right").format)
      errors.push_back("the left and right images must have one format");
    return errors;
  };
  return {s, [] { return std::make_unique<DistortKernel>(); }};
}

}  // namespace vrg::passes
