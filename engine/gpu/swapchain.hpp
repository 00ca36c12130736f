// A window surface's swapchain (docs/hmdview.md): chosen format and present mode, the images the graph's output is
// drawn into (an imported, rotating output of the compiled graph), acquisition and presentation, and recreation
// when the window changes size or the surface says the swapchain is out of date. Knows nothing of windows: the
// caller creates the surface (Context's make_surface) and says how large its framebuffer is.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/format.hpp"

namespace vrg::gpu {

class Context;

enum class PresentMode { fifo, mailbox, immediate };
std::string present_mode_name(PresentMode m);
std::optional<PresentMode> parse_present_mode(const std::string& name);

struct SwapchainOptions {
  PresentMode mode = PresentMode::fifo;
  uint32_t min_images = 3;  // frames in flight plus the one on screen
};

enum class AcquireStatus { ok, suboptimal, out_of_date };
struct Acquired {
  AcquireStatus status = AcquireStatus::ok;
  uint32_t index = 0;
};

class Swapchain {
 public:
  // Throws vrg::InputError for a present mode the surface does not offer (the message lists those it does), and
  // vrg::RuntimeFailure when the surface offers no usable format.
  Swapchain(Context& ctx, VkExtent2D framebuffer, SwapchainOptions options);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Rebuilds for the window's framebuffer size (waits for the device first). False, and nothing rebuilt, when the
  // surface is empty (a minimised window): wait for it to come back and call again.
  bool recreate(VkExtent2D framebuffer);

  vrg::Format format() const { return format_; }
  VkFormat vk_format() const { return vk_format_; }
  VkExtent2D extent() const { return extent_; }
  const std::vector<VkImage>& images() const { return images_; }
  VkImageUsageFlags usage() const { return usage_; }
  PresentMode mode() const { return options_.mode; }
  std::vector<PresentMode> offered_modes() const;

  // `signal` is signalled when the image may be written.
  Acquired acquire(VkSemaphore signal);
  // Presents image `index` once `wait` is signalled; false when the swapchain is out of date or suboptimal (the
  // caller recreates it). Present ids are passed when VK_KHR_present_id is enabled (none are here).
  bool present(uint32_t index, VkSemaphore wait);

 private:
  bool create(VkExtent2D framebuffer, VkSwapchainKHR old);
  Context& ctx_;
  SwapchainOptions options_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat vk_format_ = VK_FORMAT_UNDEFINED;
  vrg::Format format_ = vrg::Format::bgra8_srgb;
  VkColorSpaceKHR color_space_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkExtent2D extent_{};
  VkImageUsageFlags usage_ = 0;
  std::vector<VkImage> images_;
};

}  // namespace vrg::gpu
