// Checking of Vulkan results. Every Vulkan call in the engine goes through VK_CHECK, so a failure always reaches the
// user as a vrg::RuntimeFailure (exit status 1) that names the call, the result and the source line, instead of
// being ignored or turning into a crash later.
#pragma once

#include <vulkan/vulkan.h>

#include <string_view>

namespace vrg::gpu {

// The enumerator name of a result ("VK_ERROR_OUT_OF_DEVICE_MEMORY"); "VkResult(N)" for values this build does not
// know, so a newer driver's result is still reported with its number.
std::string_view vk_result_name(VkResult r);

// `file` relative to the repository root ("engine/gpu/resources.cpp"), whatever absolute path the compiler saw, so
// messages are the same on every machine.
std::string_view source_relative_path(std::string_view file);

// Throws vrg::RuntimeFailure("CALL failed with RESULT at FILE:LINE").
[[noreturn]] void fail_vk(VkResult r, const char* call, const char* file, int line);

}  // namespace vrg::gpu

// Negative results are errors; positive ones (VK_INCOMPLETE, VK_SUBOPTIMAL_KHR, VK_TIMEOUT...) are statuses the
// caller inspects itself where they matter.
#define VK_CHECK(call)                                                    \
  do {                                                                    \
    VkResult r_ = (call);                                                 \
    if (r_ < 0) ::vrg::gpu::fail_vk(r_, #call, __FILE__, __LINE__);       \
  } while (0)
