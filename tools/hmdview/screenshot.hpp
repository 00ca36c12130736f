// A presented frame as a PNG (hmdview --screenshot): the swapchain image read back after its frame has finished
// and before it is presented, its stored 8-bit values kept exactly.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "core/format.hpp"

namespace vrg::gpu {
class Context;
}

namespace vrg::hmdview {

// `image` is in PRESENT_SRC layout, its frame finished; it is left so. Throws vrg::RuntimeFailure when the
// swapchain's images cannot be read (no transfer-source usage).
void write_screenshot(gpu::Context& ctx, VkImage image, Format format, VkExtent2D extent, const std::string& path);

}  // namespace vrg::hmdview
