#include "graph/vk_barriers.hpp"

#include "gpu/resources.hpp"

namespace vrg::graph {

VkImageLayout vk_layout(Layout l) {
  switch (l) {
    case Layout::undefined: return VK_IMAGE_LAYOUT_UNDEFINED;
    case Layout::general: return VK_IMAGE_LAYOUT_GENERAL;
    case Layout::shader_read_only: return VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    case Layout::color_attachment: return VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    case Layout::depth_attachment: return VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    case Layout::transfer_src: return VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    case Layout::transfer_dst: return VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    case Layout::present_src: return VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  }
  return VK_IMAGE_LAYOUT_UNDEFINED;
}

VkPipelineStageFlags2 vk_stages(unsigned stages) {
  VkPipelineStageFlags2 f = VK_PIPELINE_STAGE_2_NONE;
  if (stages & stage_compute) f |= VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  if (stages & stage_fragment) f |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  if (stages & stage_color_output) f |= VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  if (stages & stage_depth_tests)
    f |= VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  if (stages & stage_copy) f |= VK_PIPELINE_STAGE_2_COPY_BIT;
  if (stages & stage_indirect) f |= VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
  if (stages & stage_all) f |= VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  return f;
}

VkAccessFlags2 vk_access(unsigned access) {
  VkAccessFlags2 f = VK_ACCESS_2_NONE;
  if (access & access_storage_read) f |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
  if (access & access_storage_write) f |= VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
  if (access & access_sampled_read) f |= VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
  if (access & access_color_write) f |= VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  if (access & access_depth_read) f |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  if (access & access_depth_write) f |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  if (access & access_transfer_read) f |= VK_ACCESS_2_TRANSFER_READ_BIT;
  if (access & access_transfer_write) f |= VK_ACCESS_2_TRANSFER_WRITE_BIT;
  if (access & access_indirect_read) f |= VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
  if (access & access_memory) f |= VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  return f;
}

void record_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers, const std::vector<gpu::Image*>& images,
                     const std::vector<gpu::Buffer*>& buffers) {
  if (barriers.empty()) return;
  std::vector<VkImageMemoryBarrier2> vk;
  std::vector<VkBufferMemoryBarrier2> vk_buffers;
  for (const Barrier& b : barriers) {
    const VkPipelineStageFlags2 src = vk_stages(b.src_stages), dst = vk_stages(b.dst_stages);
    if (size_t(b.resource) < buffers.size() && buffers[b.resource])
      vk_buffers.push_back(gpu::whole_buffer_barrier(buffers[b.resource]->handle(), src, vk_access(b.src_access), dst,
                                                     vk_access(b.dst_access)));
    else
      vk.push_back(gpu::whole_image_barrier(images[b.resource]->handle(), images[b.resource]->aspect(), src,
                                            vk_access(b.src_access), dst, vk_access(b.dst_access),
                                            vk_layout(b.old_layout), vk_layout(b.new_layout)));
  }
  gpu::record_barriers(cmd, vk, vk_buffers);
}

}  // namespace vrg::graph
