// The plan's barriers in Vulkan terms (synchronization2).
#pragma once

#include <vector>

#include <vulkan/vulkan.h>

#include "graph/plan.hpp"

namespace vrg::gpu {
class Buffer;
class Image;
}

namespace vrg::graph {

VkImageLayout vk_layout(Layout l);
VkPipelineStageFlags2 vk_stages(unsigned stages);
VkAccessFlags2 vk_access(unsigned access);

// Records one vkCmdPipelineBarrier2 for all of `barriers` (nothing when empty).
// `images` and `buffers` are indexed by plan resource; a barrier on a buffer resource becomes a buffer barrier.
void record_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers, const std::vector<gpu::Image*>& images,
                     const std::vector<gpu::Buffer*>& buffers);

}  // namespace vrg::graph
