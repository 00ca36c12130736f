#include "gpu/compute_kernel.hpp"

#include <string>

#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"

namespace vrg::gpu {

ComputeKernel::ComputeKernel(Context& ctx, std::string_view shader, std::vector<VkDescriptorType> bindings,
                             uint32_t push_constant_bytes, std::vector<SpecConstant> spec, std::string_view name)
    : ctx_(ctx), set_(ctx, bindings, VK_SHADER_STAGE_COMPUTE_BIT, push_constant_bytes, std::string(name)) {
  const std::string label(name);
  const ShaderModule module(ctx, shader, label);
  const Specialization specialization(spec);
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = module.handle();
  ci.stage.pName = "main";
  ci.stage.pSpecializationInfo = specialization.info();
  ci.layout = set_.pipeline_layout();
  VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_));
  ctx.count_pipeline();
  ctx.name(pipeline_, VK_OBJECT_TYPE_PIPELINE, label);
}

ComputeKernel::~ComputeKernel() {
  vkDestroyPipeline(ctx_.device(), pipeline_, nullptr);
}

void ComputeKernel::dispatch(VkCommandBuffer cmd, uint32_t groups_x, uint32_t groups_y, const void* push,
                             int slot) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  set_.bind(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, slot);
  set_.push(cmd, push);
  vkCmdDispatch(cmd, groups_x, groups_y, 1);
}

void ComputeKernel::dispatch_indirect(VkCommandBuffer cmd, const Buffer& args, VkDeviceSize offset,
                                      const void* push, int slot) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  set_.bind(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, slot);
  set_.push(cmd, push);
  vkCmdDispatchIndirect(cmd, args.handle(), offset);
}

}  // namespace vrg::gpu
