#include "gpu/pipeline_layout.hpp"

#include <algorithm>
#include <map>

#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "gpu/uniform_ring.hpp"
#include "shaders/spirv.hpp"

namespace vrg::gpu {

ShaderModule::ShaderModule(Context& ctx, std::string_view shader, const std::string& label) : ctx_(ctx) {
  const std::span<const uint32_t> code = shaders::spirv(shader);
  VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mi.codeSize = code.size_bytes();
  mi.pCode = code.data();
  VK_CHECK(vkCreateShaderModule(ctx.device(), &mi, nullptr, &module_));
  ctx.name(module_, VK_OBJECT_TYPE_SHADER_MODULE, label + " (" + std::string(shader) + ")");
}

ShaderModule::~ShaderModule() { vkDestroyShaderModule(ctx_.device(), module_, nullptr); }

Specialization::Specialization(const std::vector<SpecConstant>& spec) {
  for (const SpecConstant& s : spec) {
    entries_.push_back({s.id, uint32_t(values_.size() * sizeof(int32_t)), sizeof(int32_t)});
    values_.push_back(s.value);
  }
  info_ = {uint32_t(entries_.size()), entries_.data(), values_.size() * sizeof(int32_t), values_.data()};
}

DescriptorBinding::DescriptorBinding(Context& ctx, const std::vector<VkDescriptorType>& bindings,
                                     VkShaderStageFlags stages, uint32_t push_constant_bytes, const std::string& label)
    : ctx_(ctx), stages_(stages), push_bytes_(push_constant_bytes) {
  const VkDevice dev = ctx.device();
  std::vector<VkDescriptorSetLayoutBinding> lb;
  std::map<VkDescriptorType, uint32_t> counts;
  for (uint32_t i = 0; i < bindings.size(); ++i) {
    lb.push_back({i, bindings[i], 1, stages, nullptr});
    ++counts[bindings[i]];
  }
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = uint32_t(lb.size());
  li.pBindings = lb.data();
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &set_layout_));
  ctx.name(set_layout_, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, label);
  VkPushConstantRange range{stages, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 1;
  pli.pSetLayouts = &set_layout_;
  pli.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
  pli.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(dev, &pli, nullptr, &layout_));
  ctx.name(layout_, VK_OBJECT_TYPE_PIPELINE_LAYOUT, label);
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, n] : counts) sizes.push_back({type, n});
  if (sizes.empty()) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1});
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.maxSets = 1;
  pi.poolSizeCount = uint32_t(sizes.size());
  pi.pPoolSizes = sizes.data();
  VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &pool_));
  ctx.name(pool_, VK_OBJECT_TYPE_DESCRIPTOR_POOL, label);
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool_;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &set_layout_;
  VK_CHECK(vkAllocateDescriptorSets(dev, &ai, &set_));
  ctx.count_descriptor_set();
  ctx.name(set_, VK_OBJECT_TYPE_DESCRIPTOR_SET, label);
}

DescriptorBinding::~DescriptorBinding() {
  const VkDevice dev = ctx_.device();
  vkDestroyDescriptorPool(dev, pool_, nullptr);
  vkDestroyPipelineLayout(dev, layout_, nullptr);
  vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
}

namespace {
void write_image(VkDevice dev, VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkDescriptorImageInfo info) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pImageInfo = &info;
  vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
}
}  // namespace

void DescriptorBinding::write_storage_image(uint32_t binding, const Image& image) {
  write_image(ctx_.device(), set_, binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
              {VK_NULL_HANDLE, image.view(), VK_IMAGE_LAYOUT_GENERAL});
}

void DescriptorBinding::write_sampled_image(uint32_t binding, const Image& image, VkSampler sampler) {
  write_image(ctx_.device(), set_, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
              {sampler, image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

namespace {
void write_buffer_range(VkDevice dev, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                        VkDescriptorBufferInfo info) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = &info;
  vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
}
}  // namespace

void DescriptorBinding::write_buffer(uint32_t binding, const Buffer& buffer, VkDescriptorType type) {
  write_buffer_range(ctx_.device(), set_, binding, type, {buffer.handle(), 0, buffer.size()});
}

void DescriptorBinding::write_uniform_ring(uint32_t binding, const UniformRing& ring) {
  // One slot's region; the bind's dynamic offset picks which.
  write_buffer_range(ctx_.device(), set_, binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                     {ring.buffer().handle(), 0, ring.region_bytes()});
  std::erase_if(rings_, [binding](const auto& r) { return r.first == binding; });
  rings_.emplace_back(binding, &ring);
  std::sort(rings_.begin(), rings_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

void DescriptorBinding::bind(VkCommandBuffer cmd, VkPipelineBindPoint point, int slot) const {
  // Dynamic offsets go in binding order (Vulkan spec, vkCmdBindDescriptorSets).
  uint32_t offsets[8];
  uint32_t n = 0;
  for (const auto& [binding, ring] : rings_) offsets[n++] = ring->offset(slot % ring->slots());
  vkCmdBindDescriptorSets(cmd, point, layout_, 0, 1, &set_, n, offsets);
}

void DescriptorBinding::push(VkCommandBuffer cmd, const void* data) const {
  if (data && push_bytes_) vkCmdPushConstants(cmd, layout_, stages_, 0, push_bytes_, data);
}

}  // namespace vrg::gpu
