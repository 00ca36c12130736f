// Per-frame uniform data for frames in flight (docs/live.md): one host-mapped buffer holding a region per frame
// slot, bound once as a dynamic uniform buffer. A command buffer recorded for slot s reads region s (its dynamic
// offset), so the host writes the next frame's values while the device still reads the previous frame's.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <string_view>

#include <vulkan/vulkan.h>

#include "gpu/resources.hpp"

namespace vrg::gpu {

class UniformRing {
 public:
  UniformRing(Context& ctx, VkDeviceSize bytes_per_slot, int slots, std::string_view name);

  int slots() const { return slots_; }
  VkDeviceSize region_bytes() const { return region_; }  // what a shader sees: bytes_per_slot
  uint32_t offset(int slot) const { return uint32_t(stride_ * VkDeviceSize(slot)); }
  void* slot(int s) const { return static_cast<uint8_t*>(buffer_.mapped()) + offset(s); }
  // Writes `value` into slot s (a std140 struct the shader declares).
  template <class T>
  void write(int s, const T& value) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(slot(s), &value, sizeof(T) < region_ ? sizeof(T) : size_t(region_));
  }
  const Buffer& buffer() const { return buffer_; }

 private:
  int slots_;
  VkDeviceSize region_, stride_;
  Buffer buffer_;
};

}  // namespace vrg::gpu
