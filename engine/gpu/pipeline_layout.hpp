// What compute kernels and graphics pipelines share: shader modules from the build-time SPIR-V table, one
// descriptor set with its layout and pool, the pipeline layout with an optional push-constant range, and
// specialization constants.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace vrg::gpu {

class Context;
class Buffer;
class Image;
class UniformRing;

// A 32-bit specialization constant: an int or bool as is, a float by its bits (of_float). Values fixed for a
// pipeline belong here rather than in push constants: lavapipe reads a push constant or uniform again for every
// 8 invocations, while a specialization constant is folded into the code (docs/platform.md).
struct SpecConstant {
  uint32_t id;
  int32_t value;
  static SpecConstant of_float(uint32_t id, float v) {
    int32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return {id, bits};
  }
};

// A shader module from the build-time SPIR-V table, kept only while its pipeline is created (Vulkan allows
// destroying it then), and destroyed on every path, a failed pipeline creation included.
class ShaderModule {
 public:
  ShaderModule(Context& ctx, std::string_view shader, const std::string& label);
  ~ShaderModule();
  ShaderModule(const ShaderModule&) = delete;
  ShaderModule& operator=(const ShaderModule&) = delete;
  VkShaderModule handle() const { return module_; }

 private:
  Context& ctx_;
  VkShaderModule module_ = VK_NULL_HANDLE;
};

// Specialization info for int32 constants; keeps the storage the VkSpecializationInfo points into.
class Specialization {
 public:
  explicit Specialization(const std::vector<SpecConstant>& spec);
  const VkSpecializationInfo* info() const { return entries_.empty() ? nullptr : &info_; }

 private:
  std::vector<VkSpecializationMapEntry> entries_;
  std::vector<int32_t> values_;
  VkSpecializationInfo info_{};
};

// Set 0 of a pipeline: bindings 0..n-1 of the given types, one descriptor each, visible to `stages`.
class DescriptorBinding {
 public:
  DescriptorBinding(Context& ctx, const std::vector<VkDescriptorType>& bindings, VkShaderStageFlags stages,
                    uint32_t push_constant_bytes, const std::string& label);
  ~DescriptorBinding();
  DescriptorBinding(const DescriptorBinding&) = delete;
  DescriptorBinding& operator=(const DescriptorBinding&) = delete;

  VkPipelineLayout pipeline_layout() const { return layout_; }
  void write_storage_image(uint32_t binding, const Image& image);  // used in layout GENERAL
  void write_sampled_image(uint32_t binding, const Image& image, VkSampler sampler);  // SHADER_READ_ONLY
  void write_uniform_buffer(uint32_t binding, const Buffer& buffer) {
    write_buffer(binding, buffer, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
  }
  void write_storage_buffer(uint32_t binding, const Buffer& buffer) {
    write_buffer(binding, buffer, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  }
  void write_buffer(uint32_t binding, const Buffer& buffer, VkDescriptorType type);
  // A binding declared VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC: one slot's region of `ring` per bind.
  void write_uniform_ring(uint32_t binding, const UniformRing& ring);
  // Binds the set; every uniform ring reads its region of frame slot `slot`.
  void bind(VkCommandBuffer cmd, VkPipelineBindPoint point, int slot = 0) const;
  void push(VkCommandBuffer cmd, const void* data) const;  // all push_constant_bytes of `data`

 private:
  Context& ctx_;
  VkShaderStageFlags stages_;
  uint32_t push_bytes_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  std::vector<std::pair<uint32_t, const UniformRing*>> rings_;  // by binding number
};

}  // namespace vrg::gpu
