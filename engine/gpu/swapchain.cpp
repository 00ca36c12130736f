#include "gpu/swapchain.hpp"

#include <algorithm>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "gpu/check.hpp"
#include "gpu/context.hpp"

namespace vrg::gpu {
namespace {

VkPresentModeKHR vk_mode(PresentMode m) {
  switch (m) {
    case PresentMode::fifo: return VK_PRESENT_MODE_FIFO_KHR;
    case PresentMode::mailbox: return VK_PRESENT_MODE_MAILBOX_KHR;
    case PresentMode::immediate: return VK_PRESENT_MODE_IMMEDIATE_KHR;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

// 8-bit sRGB first: the graph's linear images are encoded on the way (the conversion the compiler inserts).
struct FormatChoice {
  VkFormat vk;
  vrg::Format format;
};
constexpr FormatChoice kPreferred[] = {{VK_FORMAT_B8G8R8A8_SRGB, vrg::Format::bgra8_srgb},
                                       {VK_FORMAT_R8G8B8A8_SRGB, vrg::Format::rgba8_srgb},
                                       {VK_FORMAT_B8G8R8A8_UNORM, vrg::Format::bgra8},
                                       {VK_FORMAT_R8G8B8A8_UNORM, vrg::Format::rgba8}};

}  // namespace

std::string present_mode_name(PresentMode m) {
  return m == PresentMode::fifo ? "fifo" : m == PresentMode::mailbox ? "mailbox" : "immediate";
}

std::optional<PresentMode> parse_present_mode(const std::string& name) {
  for (PresentMode m : {PresentMode::fifo, PresentMode::mailbox, PresentMode::immediate})
    if (present_mode_name(m) == name) return m;
  return std::nullopt;
}

Swapchain::Swapchain(Context& ctx, VkExtent2D framebuffer, SwapchainOptions options) : ctx_(ctx), options_(options) {
  if (!ctx.surface()) throw std::logic_error("a swapchain needs a Context made with a surface");
  const std::vector<PresentMode> offered = offered_modes();
  if (std::find(offered.begin(), offered.end(), options_.mode) == offered.end()) {
    std::vector<std::string> names;
    for (PresentMode m : offered) names.push_back(present_mode_name(m));
    throw InputError("--present " + present_mode_name(options_.mode) + ": the window's surface offers " +
                     join(names, ", ") + " only");
  }
  uint32_t n = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), ctx.surface(), &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical_device(), ctx.surface(), &n, formats.data()));
  for (const FormatChoice& c : kPreferred) {
    const auto it = std::find_if(formats.begin(), formats.end(), [&](const VkSurfaceFormatKHR& f) {
      return f.format == c.vk && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    });
    if (it == formats.end()) continue;
    vk_format_ = c.vk;
    format_ = c.format;
    color_space_ = it->colorSpace;
    break;
  }
  if (vk_format_ == VK_FORMAT_UNDEFINED)
    throw RuntimeFailure("the window's surface offers no 8-bit RGBA or BGRA sRGB format");
  if (!create(framebuffer, VK_NULL_HANDLE)) throw RuntimeFailure("the window's surface is empty (minimised?) at start");
}

Swapchain::~Swapchain() {
  if (swapchain_) {
    vkDeviceWaitIdle(ctx_.device());
    vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
  }
}

std::vector<PresentMode> Swapchain::offered_modes() const {
  uint32_t n = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physical_device(), ctx_.surface(), &n, nullptr));
  std::vector<VkPresentModeKHR> modes(n);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx_.physical_device(), ctx_.surface(), &n, modes.data()));
  std::vector<PresentMode> out;
  for (PresentMode m : {PresentMode::fifo, PresentMode::mailbox, PresentMode::immediate})
    if (std::find(modes.begin(), modes.end(), vk_mode(m)) != modes.end()) out.push_back(m);
  return out;
}

bool Swapchain::create(VkExtent2D framebuffer, VkSwapchainKHR old) {
  VkSurfaceCapabilitiesKHR caps{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), ctx_.surface(), &caps));
  // The surface decides the size when it knows it; otherwise the framebuffer's, within the surface's limits.
  auto within = [](uint32_t v, uint32_t lo, uint32_t hi) { return std::max(lo, std::min(v, std::max(lo, hi))); };
  const VkExtent2D extent = caps.currentExtent.width != UINT32_MAX
                                ? caps.currentExtent
                                : VkExtent2D{within(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
                                             within(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
  if (extent.width == 0 || extent.height == 0) return false;
  extent_ = extent;
  uint32_t count = std::max(options_.min_images, caps.minImageCount);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  // Transfer source for screenshots, where the surface allows it.
  usage_ = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (caps.supportedUsageFlags & (VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                                                             VK_IMAGE_USAGE_TRANSFER_DST_BIT));
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = ctx_.surface();
  ci.minImageCount = count;
  ci.imageFormat = vk_format_;
  ci.imageColorSpace = color_space_;
  ci.imageExtent = extent_;
  ci.imageArrayLayers = 1;
  ci.imageUsage = usage_;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = vk_mode(options_.mode);
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = old;
  VK_CHECK(vkCreateSwapchainKHR(ctx_.device(), &ci, nullptr, &swapchain_));
  ctx_.name(swapchain_, VK_OBJECT_TYPE_SWAPCHAIN_KHR, "window swapchain");
  if (old) vkDestroySwapchainKHR(ctx_.device(), old, nullptr);
  uint32_t n = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, nullptr));
  images_.resize(n);
  VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &n, images_.data()));
  for (uint32_t i = 0; i < n; ++i)
    ctx_.name(images_[i], VK_OBJECT_TYPE_IMAGE, "swapchain image " + std::to_string(i));
  return true;
}

bool Swapchain::recreate(VkExtent2D framebuffer) {
  VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  // The old swapchain is handed to the new one and destroyed by create() once that exists.
  VkSwapchainKHR old = swapchain_;
  swapchain_ = VK_NULL_HANDLE;
  try {
    if (create(framebuffer, old)) return true;
  } catch (...) {
    swapchain_ = old;
    throw;
  }
  swapchain_ = old;  // an empty surface: keep the old one until the window comes back
  return false;
}

Acquired Swapchain::acquire(VkSemaphore signal) {
  Acquired a;
  const VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, 10'000'000'000ull, signal, VK_NULL_HANDLE, &a.index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) a.status = AcquireStatus::out_of_date;
  else if (r == VK_SUBOPTIMAL_KHR) a.status = AcquireStatus::suboptimal;
  else if (r == VK_TIMEOUT) throw RuntimeFailure("the window's swapchain gave no image within 10 s");
  else VK_CHECK(r);
  return a;
}

bool Swapchain::present(uint32_t index, VkSemaphore wait) {
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = wait ? 1 : 0;
  pi.pWaitSemaphores = &wait;
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &index;
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  VK_CHECK(r);
  return true;
}

}  // namespace vrg::gpu
