// The plan's barriers in Vulkan terms (synchronization2).
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "graph/plan.hpp"

namespace vrg::gpu {
class Image;
}

namespace vrg::graph {

VkImageLayout vk_layout(Layout l);
VkPipelineStageFlags2 vk_stages(unsigned stages);
VkAccessFlags2 vk_access(unsigned access);

// Records one vkCmdPipelineBarrier2 for all of `barriers` (nothing when empty).
void record_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers, const std::vector<gpu::Image*>& images);

}  // namespace vrg::graph
