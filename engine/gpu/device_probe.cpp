#include "gpu/device_probe.hpp"

#include <vector>

#include "gpu/check.hpp"

namespace vrg::gpu {

namespace {

// The first family that can do graphics and compute; transfer is implied by either (Vulkan spec, queues), and one
// such family lets the whole graph run on one queue without ownership transfers.
bool find_queue_family(VkPhysicalDevice device, VkSurfaceKHR surface, DeviceProbe& probe) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    VkBool32 present = VK_TRUE;
    if (surface) VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present));
    if ((families[i].queueFlags & need) == need && families[i].queueCount > 0 && present) {
      probe.queue_family = i;
      probe.timestamp_valid_bits = families[i].timestampValidBits;
      return true;
    }
  }
  return false;
}

bool has_extension(VkPhysicalDevice device, const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
  for (uint32_t i = 0; i < count; ++i)
    if (std::string(extensions[i].extensionName) == name) return true;
  return false;
}

}  // namespace

DeviceProbe probe_device(VkPhysicalDevice device, const DeviceRequirements& required) {
  DeviceProbe probe;
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(device, &props);
  DeviceCandidate& c = probe.candidate;
  c.name = props.deviceName;
  c.type = props.deviceType;
  c.api_version = props.apiVersion;
  probe.portability_subset = has_extension(device, "VK_KHR_portability_subset");

  // Anything below 1.3 may not be queried with the 1.2/1.3 structures, so stop here.
  if (props.apiVersion < VK_API_VERSION_1_3) {
    c.why_unsuitable = "Vulkan " + api_version_string(props.apiVersion) + " only, 1.3 required";
    return probe;
  }

  VkPhysicalDeviceVulkan11Properties props11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
  VkPhysicalDeviceVulkan12Properties props12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
  props11.pNext = &props12;
  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props2.pNext = &props11;
  vkGetPhysicalDeviceProperties2(device, &props2);
  probe.driver_info = props12.driverInfo[0] ? props12.driverInfo : props12.driverName;
  probe.max_allocation_size = props11.maxMemoryAllocationSize;

  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f12.pNext = &f13;
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  f2.pNext = &f12;
  vkGetPhysicalDeviceFeatures2(device, &f2);
  probe.shader_float16 = f12.shaderFloat16;
  probe.shader_int16 = f2.features.shaderInt16;

  // Every missing feature is listed, not just the first, so one message tells the whole story.
  std::string missing;
  auto require = [&missing](VkBool32 have, const char* feature) {
    if (!have) missing += std::string(missing.empty() ? "" : ", ") + feature;
  };
  require(f13.dynamicRendering, "dynamicRendering");
  require(f13.synchronization2, "synchronization2");
  require(f12.timelineSemaphore, "timelineSemaphore");
  require(f13.maintenance4, "maintenance4");
  require(f2.features.shaderStorageImageWriteWithoutFormat, "shaderStorageImageWriteWithoutFormat");
  if (!missing.empty()) {
    c.why_unsuitable = "missing feature " + missing;
    return probe;
  }
  std::string missing_extensions;
  for (const std::string& e : required.extensions)
    if (!has_extension(device, e.c_str())) missing_extensions += (missing_extensions.empty() ? "" : ", ") + e;
  if (!missing_extensions.empty()) {
    c.why_unsuitable = "missing extension " + missing_extensions;
    return probe;
  }
  if (!find_queue_family(device, required.surface, probe)) {
    c.why_unsuitable = required.surface ? "no queue family with graphics and compute that can present to the window"
                                        : "no queue family with graphics, compute and transfer";
    return probe;
  }
  c.suitable = true;
  return probe;
}

}  // namespace vrg::gpu
