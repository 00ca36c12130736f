#include "passes/gaussian/separable_blur.hpp"

#include <cstdlib>

#include "passes/common.hpp"

namespace vrg::passes {

SeparableBlur::SeparableBlur(const graph::KernelContext& k, const std::vector<double>& w, const std::string& src,
                             const std::string& tmp, const std::string& dst, const std::string& label)
    : radius_(int(w.size()) - 1), blocked_(radius_ <= kMaxBlockedRadius) {
  std::vector<float> packed(4096, 0.0f);
  if (blocked_) {
    // The blocked shader reads tap[t] = w(|t - radius|) from the x of vec4 t, t = 0..2·radius.
    for (int t = 0; t <= 2 * radius_; ++t) packed[size_t(4 * t)] = float(w[size_t(std::abs(t - radius_))]);
  } else {
    for (size_t d = 0; d < w.size(); ++d) packed[d] = float(w[d]);
  }
  weights_ = gpu::Buffer::with_data(k.gpu, packed.data(), packed.size() * sizeof(float),
                                    VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, k.name("weights" + label));

  const std::string kind = blocked_ ? "gaussian_blocked" : "gaussian_generic";
  const std::vector<VkDescriptorType> bindings{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                               VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER};
  std::vector<gpu::SpecConstant> spec;
  if (blocked_) spec = {{0, radius_}};
  const uint32_t push = blocked_ ? 0 : sizeof(int32_t);
  horizontal_.emplace(k.gpu, shader_for(kind + "_x", k.resource(src).format), bindings, push, spec,
                      k.name("horizontal" + label));
  vertical_.emplace(k.gpu, shader_for(kind + "_y", k.resource(tmp).format), bindings, push, spec,
                    k.name("vertical" + label));
  horizontal_->bind_storage_image(0, k.image(src));
  horizontal_->bind_storage_image(1, k.image(tmp));
  horizontal_->bind_uniform_buffer(2, *weights_);
  vertical_->bind_storage_image(0, k.image(tmp));
  vertical_->bind_storage_image(1, k.image(dst));
  vertical_->bind_uniform_buffer(2, *weights_);
}

void SeparableBlur::record(VkCommandBuffer cmd, int step, vrg::Extent size) const {
  const int32_t push = radius_;
  const uint32_t per = blocked_ ? kBlock : 1u;
  const void* p = blocked_ ? nullptr : &push;
  if (step == 0)
    horizontal_->dispatch(cmd, groups(groups(size.width, per), 8), groups(size.height, 8), p);
  else
    vertical_->dispatch(cmd, groups(size.width, blocked_ ? 64 : 8), groups(groups(size.height, per), blocked_ ? 1 : 8), p);
}

}  // namespace vrg::passes
