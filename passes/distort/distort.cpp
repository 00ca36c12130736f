// `distort`: the headset panel image (REFERENCE.md section 5). Both eyes side by side, each pre-warped with the
// barrel distortion that cancels its lens, per color channel for lateral chromatic aberration, black outside the
// rendered field. The model and its coefficients come from the display profile (`--set display.distortion.*`
// overrides them); the formulas are engine/optics/distortion's, the shader only evaluates them per pixel.
#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>

#include "gpu/compute_kernel.hpp"
#include "gpu/resources.hpp"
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
    lut_ = k.pass.params.choice("method") == "lut";
    const int32_t n = int32_t(k.pass.params.integer("lut_size"));
    const auto storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    kernel_.emplace(k.gpu, shader_for(lut_ ? "distort_lut" : "distort", k.resource("left").format),
                    std::vector<VkDescriptorType>(lut_ ? 4 : 3, storage), uint32_t(sizeof u),
                    lut_ ? std::vector<gpu::SpecConstant>{{0, n}} : std::vector<gpu::SpecConstant>{}, k.name("distort"));
    kernel_->bind_storage_image(0, k.image("left"));
    kernel_->bind_storage_image(1, k.image("right"));
    kernel_->bind_storage_image(2, k.image("dst"));
    size_ = k.resource("dst").size;
    if (lut_) {
      kernel_->bind_storage_image(3, k.image("lut"));
      lut_push_ = {u, {int32_t(eye.width), int32_t(eye.height)}, n};
      frame_.emplace(k.gpu, 16, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, k.name("frame"));
      build_.emplace(k.gpu, "distort_lut", std::vector<VkDescriptorType>{storage, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                     uint32_t(sizeof lut_push_), std::vector<gpu::SpecConstant>{}, k.name("lut"));
      build_->bind_storage_image(0, k.image("lut"));
      build_->bind_uniform_buffer(1, *frame_);
    }
  }
  void update(const KernelContext&, long long frame) override {
    if (!frame_) return;
    const int32_t index = int32_t(std::min<long long>(frame, 1 << 30));
    std::memcpy(frame_->mapped(), &index, sizeof index);
  }

  void record(const KernelContext&, VkCommandBuffer cmd, int step) override {
    if (lut_ && step == 0) {
      build_->dispatch(cmd, groups(uint32_t(2 * lut_push_.n), 8), groups(uint32_t(lut_push_.n), 8), &lut_push_);
      return;
    }
    kernel_->dispatch(cmd, groups(size_.width, 8), groups(size_.height, 8), &push_);
  }

 private:
  struct LutPush {  // shaders/distort_lut.comp
    DistortPush warp;
    int32_t eye_size[2];
    int32_t n;
  };
  DistortPush push_{};
  LutPush lut_push_{};
  Extent size_{};
  bool lut_ = false;
  std::optional<gpu::ComputeKernel> kernel_, build_;
  std::optional<gpu::Buffer> frame_;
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
               "analytic: the model per pixel; lut: sample positions interpolated from an N x N map per eye and "
               "channel, built once", {"analytic", "lut"}},
              {"lut_size", ParamType::integer, "", 2, 512, ParamValue{32LL}, "", "lut: grid points per side"}};
  s.scratch = [](const ShapeQuery& q) {
    std::vector<ScratchSpec> out;
    const uint32_t n = uint32_t(q.params.integer("lut_size"));
    if (q.params.choice("method") == "lut") out.push_back({"lut", {Format::rgba32f, {2 * n, 2 * n}}, true});
    return out;
  };
  s.steps = [](const ShapeQuery& q) {
    std::vector<StepSpec> steps;
    const bool lut = q.params.choice("method") == "lut";
    if (lut) steps.push_back({"lut", {{"lut", Use::storage_read_write}}});
    StepSpec warp{"warp", {{"left", Use::storage_read}, {"right", Use::storage_read}, {"dst", Use::storage_write}}};
    if (lut) warp.uses.push_back({"lut", Use::storage_read});
    steps.push_back(warp);
    return steps;
  };
  s.output_shape = [](const ShapeQuery& q, const std::string&) {
    const Extent e = q.inputs.at("left").size;
    return OutputShape{Format::rgba16f, true, Extent{2 * e.width, e.height}, true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (!q.profile) errors.push_back("a distort pass needs a headset profile ('display:')");
    for (const std::string& e : same_format(q, "left", "right")) errors.push_back(e);
    return errors;
  };
  return {s, [] { return std::make_unique<DistortKernel>(); }};
}

}  // namespace vrg::passes
