// What the engine needs to know about one physical device before choosing it: whether it is suitable (Vulkan 1.3,
// the required features, a queue family that does everything) and, if not, exactly why, so `--device` errors can
// say it. Kept apart from device_select (pure logic) because this part talks to the driver.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "gpu/device_select.hpp"

namespace vrg::gpu {

struct DeviceProbe {
  DeviceCandidate candidate;
  uint32_t queue_family = 0;          // graphics + compute (+ transfer, implied); valid when suitable
  uint32_t timestamp_valid_bits = 0;  // of that family
  bool shader_float16 = false;        // optional features the device has
  bool shader_int16 = false;
  bool portability_subset = false;    // VK_KHR_portability_subset must then be enabled
  std::string driver_info;            // "Mesa 22.3.6 (LLVM 15.0.6)"
  VkDeviceSize max_allocation_size = 0;
};

// What a caller needs beyond the engine's own requirements: device extensions (VK_KHR_swapchain), and a surface
// the queue family must be able to present to. A device that lacks any of it is unsuitable, and why says which.
struct DeviceRequirements {
  std::vector<std::string> extensions;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
};

DeviceProbe probe_device(VkPhysicalDevice device, const DeviceRequirements& required = {});

}  // namespace vrg::gpu
