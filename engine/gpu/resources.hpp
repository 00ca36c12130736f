// RAII owners of the engine's GPU memory objects. Each is move-only and destroys what it owns exactly once, and
// everything it creates carries a debug name derived from the name it was given.
//
// Images are separate from their memory so the graph compiler can alias transient images: it creates the images,
// reads their requirements, places them in shared MemoryBlocks and binds them. Images that live on their own
// (inputs, outputs, tests) call allocate_own_memory instead.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <string_view>
#include <vector>

#include "core/format.hpp"

namespace vrg::gpu {

class Context;

// A buffer's memory, by who writes it and who reads it.
//   readback: host-visible, host-coherent, persistently mapped, host-cached where the device has it (reading
//     uncached memory back is very slow on discrete GPUs): staging for downloads, readback.
//   upload: host-visible, host-coherent, persistently mapped, written by the host every frame and read by the
//     device (uniform rings): device-local host-visible memory where the device has it (the BAR window of a
//     discrete GPU), plain host memory otherwise; never host-cached, which a discrete GPU reads across the bus.
//   device_local: memory only the device touches (a tile list written by a shader), not mapped.
// Static data the host writes once (meshes, weights) goes through Buffer::with_data, which picks for itself.
enum class BufferMemory { readback, upload, device_local };

// How Buffer::with_data fills a buffer. automatic: as the device wants it (below). staged: always through a staging
// copy into device-local memory, the discrete-GPU path, which a test exercises on any device.
enum class Staging { automatic, staged };

class Buffer {
 public:
  Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, std::string_view name,
         BufferMemory memory = BufferMemory::readback);
  // A buffer holding `bytes` (at least one byte), read by the device for its whole life. On a discrete GPU it is
  // device-local and filled through a staging buffer and a copy this call waits for; where every device-local memory
  // type is host-visible (integrated GPUs, and CPU devices such as lavapipe) it is mapped memory written directly.
  static Buffer with_data(Context& ctx, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage,
                          std::string_view name, Staging staging = Staging::automatic);
  // Where with_data placed it: true when the host writes through a mapping, false when it was staged.
  bool host_visible() const { return mapped_ != nullptr; }
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  void* mapped() const { return mapped_; }
  VkDeviceSize size() const { return size_; }

 private:
  void release() noexcept;
  Context* ctx_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

// Barriers over the whole of a buffer, or of an image of one level and one layer: what `src_stages` did
// (`src_access`) made available to and visible from `dst_stages` (`dst_access`), the image moved from layout
// `from` to `to`. On one queue family.
VkBufferMemoryBarrier2 whole_buffer_barrier(VkBuffer buffer, VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                                            VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);
VkImageMemoryBarrier2 whole_image_barrier(VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags2 src_stages,
                                          VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages,
                                          VkAccessFlags2 dst_access, VkImageLayout from, VkImageLayout to);
// Records barriers (either list may be empty).
void record_barriers(VkCommandBuffer cmd, const std::vector<VkImageMemoryBarrier2>& images,
                     const std::vector<VkBufferMemoryBarrier2>& buffers = {});
// Makes what transfer commands wrote visible to the host's reads after the submission's fence: a fence alone does
// not, even in coherent memory (the Vulkan specification's host access rules), though lavapipe needs none.
void host_read_barrier(VkCommandBuffer cmd);
// Records whole_buffer_barrier(buffer, ...).
void buffer_barrier(VkCommandBuffer cmd, const Buffer& buffer, VkPipelineStageFlags2 src_stages,
                    VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access);

// A 2D image: one mip level, one layer, one sample, optimal tiling, created in VK_IMAGE_LAYOUT_UNDEFINED. Not bound
// to memory until bind() or allocate_own_memory(). Throws vrg::InputError for an empty extent or one beyond the
// device's limit for this format and usage (the graph asked for it), vrg::RuntimeFailure when the device cannot
// make this format with this usage at all.
class Image {
 public:
  Image(Context& ctx, vrg::Format format, vrg::Extent extent, VkImageUsageFlags usage, std::string_view name);
  // An image the caller owns (a swapchain image): this object makes and owns only its view, and never destroys the
  // image or binds memory to it.
  static Image wrap(Context& ctx, VkImage image, vrg::Format format, vrg::Extent extent, VkImageUsageFlags usage,
                    std::string_view name);
  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  // The whole-image view (depth aspect for d32, color otherwise). Exists once memory is bound and the usage allows
  // views (sampled, storage or an attachment); throws vrg::RuntimeFailure otherwise.
  VkImageView view() const;
  bool has_view() const { return view_ != VK_NULL_HANDLE; }
  vrg::Format format() const { return format_; }
  vrg::Extent extent() const { return extent_; }
  VkFormat vk_format() const;
  VkImageAspectFlags aspect() const;
  VkImageUsageFlags usage() const { return usage_; }
  const std::string& name() const { return name_; }
  bool bound() const { return bound_; }
  VkMemoryRequirements requirements() const { return requirements_; }

  // Binds at `offset` of `memory` (which the caller keeps alive longer than this image), then creates the view,
  // named "<name> view". Binding twice is an error.
  void bind(VkDeviceMemory memory, VkDeviceSize offset);
  // Allocates device-local memory for this image alone ("<name> memory") and binds it.
  void allocate_own_memory();

 private:
  void release() noexcept;
  Context* ctx_ = nullptr;
  std::string name_;
  vrg::Format format_ = vrg::Format::rgba8;
  vrg::Extent extent_;
  VkImageUsageFlags usage_ = 0;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkDeviceMemory own_memory_ = VK_NULL_HANDLE;
  VkMemoryRequirements requirements_{};
  bool bound_ = false;
  bool owns_image_ = true;
  Image() = default;
  void create_view();
};

// One device-local VkDeviceMemory that several aliased images share. `type_bits` is the intersection of the
// memoryTypeBits of every image placed in it.
class MemoryBlock {
 public:
  MemoryBlock(Context& ctx, VkDeviceSize size, uint32_t type_bits, std::string_view name);
  ~MemoryBlock();
  MemoryBlock(MemoryBlock&& other) noexcept;
  MemoryBlock& operator=(MemoryBlock&& other) noexcept;
  MemoryBlock(const MemoryBlock&) = delete;
  MemoryBlock& operator=(const MemoryBlock&) = delete;

  VkDeviceMemory handle() const { return memory_; }
  VkDeviceSize size() const { return size_; }

 private:
  void release() noexcept;
  Context* ctx_ = nullptr;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
};

// A nearest-filter, clamp-to-edge sampler: for shaders that fetch texels themselves (texelFetch) from images
// bound as sampled, such as depth buffers, which cannot be storage images.
class Sampler {
 public:
  Sampler(Context& ctx, std::string_view name);
  ~Sampler();
  Sampler(const Sampler&) = delete;
  Sampler& operator=(const Sampler&) = delete;
  VkSampler handle() const { return sampler_; }

 private:
  Context& ctx_;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

// "transfer-src|storage": for messages about images and buffers.
std::string image_usage_string(VkImageUsageFlags usage);

}  // namespace vrg::gpu
