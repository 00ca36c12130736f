// A compute pipeline with its descriptor set: the one way passes dispatch compute work. Shaders come from the
// build-time SPIR-V table (shaders/spirv.hpp); specialization constants fix loop bounds at pipeline creation.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/pipeline_layout.hpp"

namespace vrg::gpu {

class ComputeKernel {
 public:
  // `bindings`: the descriptor type of bindings 0..n-1 of set 0.
  ComputeKernel(Context& ctx, std::string_view shader, std::vector<VkDescriptorType> bindings,
                uint32_t push_constant_bytes, std::vector<SpecConstant> spec, std::string_view name);
  ~ComputeKernel();
  ComputeKernel(const ComputeKernel&) = delete;
  ComputeKernel& operator=(const ComputeKernel&) = delete;

  void bind_storage_image(uint32_t binding, const Image& image) { set_.write_storage_image(binding, image); }
  void bind_sampled_image(uint32_t binding, const Image& image, VkSampler sampler) {
    set_.write_sampled_image(binding, image, sampler);
  }
  void bind_uniform_buffer(uint32_t binding, const Buffer& buffer) { set_.write_uniform_buffer(binding, buffer); }
  void bind_storage_buffer(uint32_t binding, const Buffer& buffer) { set_.write_storage_buffer(binding, buffer); }
  void bind_uniform_ring(uint32_t binding, const UniformRing& ring) { set_.write_uniform_ring(binding, ring); }

  // `slot`: the frame slot whose region each bound uniform ring is read from.
  void dispatch(VkCommandBuffer cmd, uint32_t groups_x, uint32_t groups_y, const void* push = nullptr,
                int slot = 0) const;
  // The group counts come from `args` at `offset` (a VkDispatchIndirectCommand written on the device).
  void dispatch_indirect(VkCommandBuffer cmd, const Buffer& args, VkDeviceSize offset, const void* push = nullptr,
                         int slot = 0) const;

 private:
  Context& ctx_;
  DescriptorBinding set_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace vrg::gpu
