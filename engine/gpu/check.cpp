#include "gpu/check.hpp"

#include <string>

#include "core/diagnostics.hpp"

namespace vrg::gpu {

std::string_view vk_result_name(VkResult r) {
  switch (r) {
    // Core 1.0 - 1.3.
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_NOT_READY: return "VK_NOT_READY";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_EVENT_SET: return "VK_EVENT_SET";
    case VK_EVENT_RESET: return "VK_EVENT_RESET";
    case VK_INCOMPLETE: return "VK_INCOMPLETE";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_FRAGMENTED_POOL: return "VK_ERROR_FRAGMENTED_POOL";
    case VK_ERROR_UNKNOWN: return "VK_ERROR_UNKNOWN";
    case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
    case VK_ERROR_INVALID_EXTERNAL_HANDLE: return "VK_ERROR_INVALID_EXTERNAL_HANDLE";
    case VK_ERROR_FRAGMENTATION: return "VK_ERROR_FRAGMENTATION";
    case VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS: return "VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS";
    case VK_PIPELINE_COMPILE_REQUIRED: return "VK_PIPELINE_COMPILE_REQUIRED";
    // Extensions the engine can meet: the swapchain of hmdview and the validation layer.
    case VK_ERROR_SURFACE_LOST_KHR: return "VK_ERROR_SURFACE_LOST_KHR";
    case VK_ERROR_NATIVE_WINDOW_IN_USE_KHR: return "VK_ERROR_NATIVE_WINDOW_IN_USE_KHR";
    case VK_SUBOPTIMAL_KHR: return "VK_SUBOPTIMAL_KHR";
    case VK_ERROR_OUT_OF_DATE_KHR: return "VK_ERROR_OUT_OF_DATE_KHR";
    case VK_ERROR_INCOMPATIBLE_DISPLAY_KHR: return "VK_ERROR_INCOMPATIBLE_DISPLAY_KHR";
    case VK_ERROR_VALIDATION_FAILED_EXT: return "VK_ERROR_VALIDATION_FAILED_EXT";
    case VK_ERROR_INVALID_SHADER_NV: return "VK_ERROR_INVALID_SHADER_NV";
    case VK_ERROR_NOT_PERMITTED_KHR: return "VK_ERROR_NOT_PERMITTED_KHR";
    case VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT: return "VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT";
    case VK_ERROR_COMPRESSION_EXHAUSTED_EXT: return "VK_ERROR_COMPRESSION_EXHAUSTED_EXT";
    default: break;
  }
  // A static buffer would not be thread-safe; thread_local keeps the view valid until the next unknown value on
  // this thread, which is long enough for building one message.
  thread_local std::string unknown;
  unknown = "VkResult(" + std::to_string(static_cast<long long>(r)) + ")";
  return unknown;
}

std::string_view source_relative_path(std::string_view file) {
  // This file lives at <root>/engine/gpu/check.cpp, so its own __FILE__ tells the prefix the compiler puts in front
  // of every path of this build. That is exact, and does not depend on folder names.
  constexpr std::string_view self = __FILE__;
  constexpr std::string_view self_rel = "engine/gpu/check.cpp";
  if (self.size() >= self_rel.size() && self.substr(self.size() - self_rel.size()) == self_rel) {
    std::string_view root = self.substr(0, self.size() - self_rel.size());
    if (!root.empty() && file.substr(0, root.size()) == root) return file.substr(root.size());
  }
  // Otherwise (a file compiled with another prefix): cut before the last top-level source folder in the path.
  size_t best = std::string_view::npos;
  for (std::string_view dir : {"/engine/", "/passes/", "/tools/", "/tests/"}) {
    size_t at = file.rfind(dir);
    if (at != std::string_view::npos && (best == std::string_view::npos || at > best)) best = at;
  }
  return best == std::string_view::npos ? file : file.substr(best + 1);
}

void fail_vk(VkResult r, const char* call, const char* file, int line) {
  std::string message = std::string(call) + " failed with " + std::string(vk_result_name(r)) + " at " +
                        std::string(source_relative_path(file)) + ":" + std::to_string(line);
  if (r == VK_ERROR_DEVICE_LOST) message += " (the device was lost: a driver crash, reset or timeout)";
  throw vrg::RuntimeFailure(message);
}

}  // namespace vrg::gpu
