#include "gpu/formats.hpp"

#include <string>

#include "core/diagnostics.hpp"

namespace vrg::gpu {

VkFormat to_vk_format(vrg::Format f) {
  switch (f) {
    case vrg::Format::rgba8: return VK_FORMAT_R8G8B8A8_UNORM;
    case vrg::Format::rgba16f: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case vrg::Format::rgba32f: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case vrg::Format::r32f: return VK_FORMAT_R32_SFLOAT;
    case vrg::Format::d32: return VK_FORMAT_D32_SFLOAT;
    case vrg::Format::bgra8: return VK_FORMAT_B8G8R8A8_UNORM;
    case vrg::Format::bgra8_srgb: return VK_FORMAT_B8G8R8A8_SRGB;
    case vrg::Format::rgba8_srgb: return VK_FORMAT_R8G8B8A8_SRGB;
  }
  // Only reachable with a value cast from outside the enum; report it rather than return garbage.
  throw vrg::RuntimeFailure("to_vk_format: invalid vrg::Format value " + std::to_string(static_cast<int>(f)));
}

VkImageAspectFlags format_aspect(vrg::Format f) {
  return vrg::format_is_depth(f) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

}  // namespace vrg::gpu
