#include "gpu/compute_kernel.hpp"

#include <map>

#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "shaders/spirv.hpp"

namespace vrg::gpu {

ComputeKernel::ComputeKernel(Context& ctx, std::string_view shader, std::vector<VkDescriptorType> bindings,
                             uint32_t push_constant_bytes, std::vector<SpecConstant> spec, std::string_view name)
    : ctx_(ctx), push_bytes_(push_constant_bytes) {
  const VkDevice dev = ctx.device();
  const std::string label(name);
  const std::span<const uint32_t> code = shaders::spirv(shader);
  VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mi.codeSize = code.size_bytes();
  mi.pCode = code.data();
  VK_CHECK(vkCreateShaderModule(dev, &mi, nullptr, &module_));
  ctx.name(module_, VK_OBJECT_TYPE_SHADER_MODULE, label + " (" + std::string(shader) + ")");

  std::vector<VkDescriptorSetLayoutBinding> lb;
  std::map<VkDescriptorType, uint32_t> counts;
  for (uint32_t i = 0; i < bindings.size(); ++i) {
    lb.push_back({i, bindings[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    ++counts[bindings[i]];
  }
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = uint32_t(lb.size());
  li.pBindings = lb.data();
  VK_CHECK(vkCreateDescriptorSetLayout(dev, &li, nullptr, &set_layout_));
  ctx.name(set_layout_, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, label);

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 1;
  pli.pSetLayouts = &set_layout_;
  pli.pushConstantRangeCount = push_constant_bytes ? 1 : 0;
  pli.pPushConstantRanges = &range;
  VK_CHECK(vkCreatePipelineLayout(dev, &pli, nullptr, &layout_));
  ctx.name(layout_, VK_OBJECT_TYPE_PIPELINE_LAYOUT, label);

  std::vector<VkSpecializationMapEntry> entries;
  std::vector<int32_t> values;
  for (const SpecConstant& s : spec) {
    entries.push_back({s.id, uint32_t(values.size() * sizeof(int32_t)), sizeof(int32_t)});
    values.push_back(s.value);
  }
  VkSpecializationInfo si{uint32_t(entries.size()), entries.data(), values.size() * sizeof(int32_t), values.data()};
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module_;
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = spec.empty() ? nullptr : &si;
  ci.layout = layout_;
  VK_CHECK(vkCreateComputePipelines(dev, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_));
  ctx.name(pipeline_, VK_OBJECT_TYPE_PIPELINE, label);

  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, n] : counts) sizes.push_back({type, n});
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
  ctx.name(set_, VK_OBJECT_TYPE_DESCRIPTOR_SET, label);
}

ComputeKernel::~ComputeKernel() {
  const VkDevice dev = ctx_.device();
  vkDestroyDescriptorPool(dev, pool_, nullptr);
  vkDestroyPipeline(dev, pipeline_, nullptr);
  vkDestroyPipelineLayout(dev, layout_, nullptr);
  vkDestroyDescriptorSetLayout(dev, set_layout_, nullptr);
  vkDestroyShaderModule(dev, module_, nullptr);
}

namespace {
void write_image(VkDevice dev, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                 VkDescriptorImageInfo info) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pImageInfo = &info;
  vkUpdateDescriptorSets(dev, 1, &w, 0, nullptr);
}
}  // namespace

void ComputeKernel::bind_storage_image(uint32_t binding, const Image& image) {
  write_image(ctx_.device(), set_, binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
              {VK_NULL_HANDLE, image.view(), VK_IMAGE_LAYOUT_GENERAL});
}

void ComputeKernel::bind_sampled_image(uint32_t binding, const Image& image, VkSampler sampler) {
  write_image(ctx_.device(), set_, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
              {sampler, image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
}

void ComputeKernel::bind_uniform_buffer(uint32_t binding, const Buffer& buffer) {
  VkDescriptorBufferInfo info{buffer.handle(), 0, buffer.size()};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  w.pBufferInfo = &info;
  vkUpdateDescriptorSets(ctx_.device(), 1, &w, 0, nullptr);
}

void ComputeKernel::dispatch(VkCommandBuffer cmd, uint32_t groups_x, uint32_t groups_y, const void* push) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  if (push && push_bytes_) vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
  vkCmdDispatch(cmd, groups_x, groups_y, 1);
}

}  // namespace vrg::gpu
