// The separable Gaussian blur's GPU half, shared by the gaussian pass and foveate's layers: the weights buffer and
// the horizontal and vertical kernels (src -> tmp -> dst). Radii up to kMaxBlockedRadius use the register-blocked
// shaders (shaders/gaussian_blocked.comp, BLOCK outputs per invocation), larger ones the per-pixel generic shaders.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/compute_kernel.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"

namespace vrg::passes {

class SeparableBlur {
 public:
  static constexpr int kMaxBlockedRadius = 32;
  static constexpr int kMaxRadius = 4095;  // the weights buffer holds 4096 taps
  static constexpr uint32_t kBlock = 4;    // BLOCK in shaders/gaussian_blocked.comp (vertical workgroups: 64x1)

  // `half_kernel`: w(0..radius), from engine/optics/gaussian. The three names are bindings of the pass.
  SeparableBlur(const graph::KernelContext& k, const std::vector<double>& half_kernel, const std::string& src,
                const std::string& tmp, const std::string& dst, const std::string& label);
  // Step 0 blurs along x (src -> tmp), step 1 along y (tmp -> dst), over an image of `size`.
  void record(VkCommandBuffer cmd, int step, vrg::Extent size) const;

 private:
  int radius_ = 0;
  bool blocked_ = true;
  std::optional<gpu::Buffer> weights_;
  std::optional<gpu::ComputeKernel> horizontal_, vertical_;
};

}  // namespace vrg::passes
