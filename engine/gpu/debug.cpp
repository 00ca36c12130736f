#include "gpu/debug.hpp"

#include <cstdio>
#include <string>

#include "gpu/check.hpp"
#include "gpu/context.hpp"

namespace vrg::gpu {

DebugUtils DebugUtils::load(VkInstance instance) {
  // Instance-level lookup: these are instance-extension commands, and vkGetDeviceProcAddr is not guaranteed to
  // return them.
  DebugUtils d;
  d.create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  d.destroy_messenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  d.set_object_name = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
  d.begin_label = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdBeginDebugUtilsLabelEXT"));
  d.end_label = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdEndDebugUtilsLabelEXT"));
  // All or nothing, so callers test one pointer.
  if (!d.create_messenger || !d.destroy_messenger || !d.set_object_name || !d.begin_label || !d.end_label) d = {};
  return d;
}

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* counters = static_cast<ValidationCounters*>(user);
  const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  if (counters) (error ? counters->errors : counters->warnings).fetch_add(1, std::memory_order_relaxed);
  const char* message = data && data->pMessage ? data->pMessage : "(no message)";
  // One fprintf per message so lines from several threads do not interleave mid-line.
  std::fprintf(stderr, "vulkan validation %s: %s\n", error ? "error" : "warning", message);
  // VK_FALSE: never abort the call; the count is what fails a test.
  return VK_FALSE;
}

}  // namespace

VkDebugUtilsMessengerCreateInfoEXT messenger_create_info(ValidationCounters* counters) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = on_message;
  info.pUserData = counters;
  return info;
}

// Context's naming and labelling members live here, with the rest of the debug-utils code.
void Context::set_name(VkObjectType type, uint64_t handle, std::string_view name) const {
  if (!debug_.available() || !device_ || handle == 0) return;
  const std::string text(name);  // the API wants a terminated string
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = text.c_str();
  VK_CHECK(debug_.set_object_name(device_, &info));
}

void Context::begin_label(VkCommandBuffer cmd, std::string_view label) const {
  if (!debug_.available()) return;
  const std::string text(label);
  VkDebugUtilsLabelEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  info.pLabelName = text.c_str();
  debug_.begin_label(cmd, &info);
}

void Context::end_label(VkCommandBuffer cmd) const {
  if (debug_.available()) debug_.end_label(cmd);
}

ScopedLabel::ScopedLabel(const Context& ctx, VkCommandBuffer cmd, std::string_view label) : ctx_(ctx), cmd_(cmd) {
  ctx_.begin_label(cmd_, label);
}

ScopedLabel::~ScopedLabel() { ctx_.end_label(cmd_); }

}  // namespace vrg::gpu
