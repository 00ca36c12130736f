// VK_EXT_debug_utils: the validation messenger that makes every validation message visible and countable (a test
// fails on any error), and the object names and command-buffer labels that make a RenderDoc capture read like the
// graph (docs/design.md, engine rules). All of it degrades to no-ops when the extension is absent.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <string_view>

namespace vrg::gpu {

class Context;

// Counts of the messages the messenger saw. Atomics, because the validation layer calls back from whichever thread
// made the Vulkan call.
struct ValidationCounters {
  std::atomic<int> errors{0};
  std::atomic<int> warnings{0};
};

// The extension's entry points for one instance; null where the extension is not enabled.
struct DebugUtils {
  PFN_vkCreateDebugUtilsMessengerEXT create_messenger = nullptr;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_messenger = nullptr;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name = nullptr;
  PFN_vkCmdBeginDebugUtilsLabelEXT begin_label = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT end_label = nullptr;

  static DebugUtils load(VkInstance instance);
  bool available() const { return set_object_name != nullptr; }
};

// Messenger settings for warnings and errors of every message type, reporting into `counters`. Used both for the
// messenger object and chained into VkInstanceCreateInfo, so problems during instance creation are caught too.
VkDebugUtilsMessengerCreateInfoEXT messenger_create_info(ValidationCounters* counters);

// A labelled region of a command buffer for the lifetime of the object; each pass records inside one.
class ScopedLabel {
 public:
  ScopedLabel(const Context& ctx, VkCommandBuffer cmd, std::string_view label);
  ~ScopedLabel();
  ScopedLabel(const ScopedLabel&) = delete;
  ScopedLabel& operator=(const ScopedLabel&) = delete;

 private:
  const Context& ctx_;
  VkCommandBuffer cmd_;
};

}  // namespace vrg::gpu
