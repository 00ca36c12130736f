// Mapping of the graph's formats (core/format.hpp) to Vulkan. The graph layer stays Vulkan-free; this is the one
// place that knows which VkFormat and aspect each graph format is.
#pragma once

#include <vulkan/vulkan.h>

#include "core/format.hpp"

namespace vrg::gpu {

VkFormat to_vk_format(vrg::Format f);

// The aspect an image view, barrier or copy of this format uses: depth for d32, color otherwise.
VkImageAspectFlags format_aspect(vrg::Format f);

}  // namespace vrg::gpu
