#include "gpu/uniform_ring.hpp"

#include "gpu/context.hpp"

namespace vrg::gpu {
namespace {
VkDeviceSize aligned(VkDeviceSize bytes, VkDeviceSize alignment) {
  if (alignment == 0) return bytes;
  return (bytes + alignment - 1) / alignment * alignment;
}
}  // namespace

UniformRing::UniformRing(Context& ctx, VkDeviceSize bytes_per_slot, int slots, std::string_view name)
    : slots_(slots),
      region_(bytes_per_slot),
      stride_(aligned(bytes_per_slot, ctx.min_uniform_offset_alignment())),
      buffer_(ctx, stride_ * VkDeviceSize(slots), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, name, BufferMemory::upload) {
  std::memset(buffer_.mapped(), 0, size_t(stride_ * VkDeviceSize(slots)));
}

}  // namespace vrg::gpu
