#include "gpu/graphics_pipeline.hpp"

#include <optional>

#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"

namespace vrg::gpu {

GraphicsPipeline::GraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc, std::string_view name)
    : ctx_(ctx),
      set_(ctx, desc.bindings,
           VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, desc.push_constant_bytes, std::string(name)) {
  const VkDevice dev = ctx.device();
  const std::string label(name);
  const bool fragment = !desc.fragment_shader.empty();
  const ShaderModule vs(ctx, desc.vertex_shader, label);
  std::optional<ShaderModule> fs;
  if (fragment) fs.emplace(ctx, desc.fragment_shader, label);
  const Specialization specialization(desc.spec);
  VkPipelineShaderStageCreateInfo st[2]{};
  const uint32_t stages = fragment ? 2 : 1;
  for (uint32_t i = 0; i < stages; ++i) {
    st[i].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    st[i].stage = i == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
    st[i].module = i == 0 ? vs.handle() : fs->handle();
    st[i].pName = "main";
    st[i].pSpecializationInfo = specialization.info();
  }
  VkVertexInputBindingDescription binding{0, desc.vertex_stride, VK_VERTEX_INPUT_RATE_VERTEX};
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = desc.attributes.empty() ? 0 : 1;  // a full-screen triangle has no vertices
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = uint32_t(desc.attributes.size());
  vi.pVertexAttributeDescriptions = desc.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;  // the teapot is not closed: its inside shows through the spout and lid
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = desc.depth_format != VK_FORMAT_UNDEFINED;
  ds.depthWriteEnable = ds.depthTestEnable && desc.depth_write;
  ds.depthCompareOp = desc.depth_compare;
  std::vector<VkPipelineColorBlendAttachmentState> blend(desc.color_formats.size());
  for (auto& b : blend) b.colorWriteMask = fragment ? 0xF : 0;  // without a fragment shader colors are undefined
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = uint32_t(blend.size());
  cb.pAttachments = blend.data();
  const VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dyn;
  VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  ri.colorAttachmentCount = uint32_t(desc.color_formats.size());
  ri.pColorAttachmentFormats = desc.color_formats.data();
  ri.depthAttachmentFormat = desc.depth_format;
  VkGraphicsPipelineCreateInfo gi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  gi.pNext = &ri;
  gi.stageCount = stages;
  gi.pStages = st;
  gi.pVertexInputState = &vi;
  gi.pInputAssemblyState = &ia;
  gi.pViewportState = &vp;
  gi.pRasterizationState = &rs;
  gi.pMultisampleState = &ms;
  gi.pDepthStencilState = &ds;
  gi.pColorBlendState = &cb;
  gi.pDynamicState = &dy;
  gi.layout = set_.pipeline_layout();
  VK_CHECK(vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &gi, nullptr, &pipeline_));
  ctx.count_pipeline();
  ctx.name(pipeline_, VK_OBJECT_TYPE_PIPELINE, label);
}

GraphicsPipeline::~GraphicsPipeline() { vkDestroyPipeline(ctx_.device(), pipeline_, nullptr); }

void GraphicsPipeline::bind(VkCommandBuffer cmd, uint32_t width, uint32_t height, int slot) const {
  bind(cmd, {{0, 0}, {width, height}}, width, height, slot);
}

void GraphicsPipeline::bind(VkCommandBuffer cmd, VkRect2D area, uint32_t width, uint32_t height, int slot) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  set_.bind(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, slot);
  const VkViewport viewport{0, 0, float(width), float(height), 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &area);
}

void GraphicsPipeline::begin(VkCommandBuffer cmd, uint32_t width, uint32_t height, uint32_t color_count,
                             const VkRenderingAttachmentInfo* colors, const VkRenderingAttachmentInfo* depth,
                             int slot) const {
  begin(cmd, {{0, 0}, {width, height}}, width, height, color_count, colors, depth, slot);
}

void GraphicsPipeline::begin(VkCommandBuffer cmd, VkRect2D area, uint32_t width, uint32_t height, uint32_t color_count,
                             const VkRenderingAttachmentInfo* colors, const VkRenderingAttachmentInfo* depth,
                             int slot) const {
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = area;
  ri.layerCount = 1;
  ri.colorAttachmentCount = color_count;
  ri.pColorAttachments = colors;
  ri.pDepthAttachment = depth;
  vkCmdBeginRendering(cmd, &ri);
  bind(cmd, area, width, height, slot);
}

void GraphicsPipeline::bind_mesh(VkCommandBuffer cmd, const Buffer& vertices, const Buffer& indices) {
  const VkDeviceSize offset = 0;
  const VkBuffer vb = vertices.handle();
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  vkCmdBindIndexBuffer(cmd, indices.handle(), 0, VK_INDEX_TYPE_UINT32);
}

}  // namespace vrg::gpu
