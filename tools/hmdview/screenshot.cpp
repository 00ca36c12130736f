#include "screenshot.hpp"

#include <cmath>

#include "core/diagnostics.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "io/pixels.hpp"
#include "io/png.hpp"

namespace vrg::hmdview {
namespace {

// The swapchain image's layout changed around the copy, everything before it finished first.
void transition(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to) {
  gpu::record_barriers(cmd, {gpu::whole_image_barrier(image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                                      VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                                      VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT, from, to)});
}

}  // namespace

void write_screenshot(gpu::Context& ctx, VkImage image, Format format, VkExtent2D extent, const std::string& path) {
  const Extent size{extent.width, extent.height};
  const size_t bytes = size.pixels() * size_t(format_bytes_per_pixel(format));
  gpu::Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "screenshot");
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    transition(cmd, image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1, &region);
    transition(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    gpu::host_read_barrier(cmd);
  });
  const auto* p = static_cast<const uint8_t*>(staging.mapped());
  io::ImageF img = io::unpack_pixels({p, size_t(bytes)}, format, size);
  // The stored values are sRGB codes already (the conversion encoded them); back to linear so the PNG writer's
  // encoding gives exactly those codes again. A UNORM image holds the codes the shader encoded, the same way.
  for (size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = i % 4 == 3 ? img.data[i] : io::srgb8_to_linear(uint8_t(std::lround(img.data[i] * 255)));
  io::write_png(path, img);
}

}  // namespace vrg::hmdview
