#include "gpu/resources.hpp"

#include <cstring>
#include <optional>
#include <utility>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/formats.hpp"

namespace vrg::gpu {

namespace {

// One allocation, checked against the device's single-allocation limit first: exceeding it is undefined behaviour
// rather than an error result on some drivers, so it must be caught here with a message that says what happened.
VkDeviceMemory allocate(const Context& ctx, VkDeviceSize size, uint32_t type, const std::string& name) {
  if (ctx.max_allocation_size() != 0 && size > ctx.max_allocation_size())
    throw vrg::RuntimeFailure("cannot allocate " + std::to_string(size) + " bytes for '" + name +
                              "': the device's largest allocation is " + std::to_string(ctx.max_allocation_size()) +
                              " bytes");
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  const VkResult result = vkAllocateMemory(ctx.device(), &info, nullptr, &memory);
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw vrg::RuntimeFailure("out of memory: cannot allocate " + human_bytes(size) + " of device memory for '" +
                              name + "' (" + std::string(vk_result_name(result)) + ")");
  VK_CHECK(result);
  ctx.count_memory_allocation();
  ctx.name(memory, VK_OBJECT_TYPE_DEVICE_MEMORY, name);
  return memory;
}

// Usages that permit an image view (VUID-VkImageViewCreateInfo-image-04441); a transfer-only image has none.
constexpr VkImageUsageFlags kViewUsages = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                          VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;

}  // namespace

std::string image_usage_string(VkImageUsageFlags usage) {
  static const std::pair<VkImageUsageFlags, const char*> names[] = {
      {VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "transfer-src"},
      {VK_IMAGE_USAGE_TRANSFER_DST_BIT, "transfer-dst"},
      {VK_IMAGE_USAGE_SAMPLED_BIT, "sampled"},
      {VK_IMAGE_USAGE_STORAGE_BIT, "storage"},
      {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, "color-attachment"},
      {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, "depth-stencil-attachment"},
      {VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, "transient-attachment"},
      {VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT, "input-attachment"},
  };
  std::string out;
  for (const auto& [bit, text] : names)
    if (usage & bit) out += std::string(out.empty() ? "" : "|") + text;
  return out.empty() ? "none" : out;
}

// ---- Sampler ----

Sampler::Sampler(Context& ctx, std::string_view name) : ctx_(ctx) {
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VK_CHECK(vkCreateSampler(ctx.device(), &si, nullptr, &sampler_));
  ctx.name(sampler_, VK_OBJECT_TYPE_SAMPLER, std::string(name));
}

Sampler::~Sampler() { vkDestroySampler(ctx_.device(), sampler_, nullptr); }

// ---- Buffer ----

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, std::string_view name, BufferMemory where)
    : ctx_(&ctx), size_(size) {
  const std::string n(name);
  if (size == 0) throw vrg::RuntimeFailure("buffer '" + n + "': size 0 (Vulkan buffers cannot be empty)");
  try {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(ctx.device(), &info, nullptr, &buffer_));
    ctx.name(buffer_, VK_OBJECT_TYPE_BUFFER, n);
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(ctx.device(), buffer_, &req);
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    std::optional<uint32_t> type;
    switch (where) {
      case BufferMemory::device_local:
        type = ctx.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        break;
      case BufferMemory::readback:
        type = ctx.try_find_memory_type(req.memoryTypeBits, host | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
        break;
      case BufferMemory::upload:
        type = ctx.try_find_memory_type(req.memoryTypeBits, host | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        if (!type) type = ctx.try_find_memory_type(req.memoryTypeBits, host, VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
        break;
    }
    if (!type) type = ctx.find_memory_type(req.memoryTypeBits, host);
    memory_ = allocate(ctx, req.size, *type, n + " memory");
    VK_CHECK(vkBindBufferMemory(ctx.device(), buffer_, memory_, 0));
    if (where != BufferMemory::device_local) VK_CHECK(vkMapMemory(ctx.device(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
  } catch (...) {
    release();
    throw;
  }
}

Buffer Buffer::with_data(Context& ctx, const void* bytes, VkDeviceSize size, VkBufferUsageFlags usage,
                         std::string_view name, Staging staging) {
  // Staging pays only where device-local memory is not what the host can map: on a discrete GPU vertex fetches
  // and uniform reads from host memory cross the bus every frame.
  if (staging == Staging::automatic && ctx.device_local_is_host_visible()) {
    Buffer b(ctx, size, usage, name, BufferMemory::upload);
    std::memcpy(b.mapped(), bytes, size_t(size));
    return b;
  }
  Buffer source(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, std::string(name) + " staging", BufferMemory::upload);
  std::memcpy(source.mapped(), bytes, size_t(size));
  Buffer b(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, name, BufferMemory::device_local);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, source.handle(), b.handle(), 1, &region);
    // Later submissions on this queue read it at any stage; the barrier orders them after the copy.
    buffer_barrier(cmd, b, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  });
  return b;
}

namespace {
// The fields a buffer and an image barrier share: the two scopes, no queue family transfer.
template <typename Barrier>
Barrier scoped_barrier(VkStructureType type, VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                       VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access) {
  Barrier b{type};
  b.srcStageMask = src_stages;
  b.srcAccessMask = src_access;
  b.dstStageMask = dst_stages;
  b.dstAccessMask = dst_access;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  return b;
}
}  // namespace

VkBufferMemoryBarrier2 whole_buffer_barrier(VkBuffer buffer, VkPipelineStageFlags2 src_stages, VkAccessFlags2 src_access,
                                            VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access) {
  auto b = scoped_barrier<VkBufferMemoryBarrier2>(VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2, src_stages, src_access,
                                                  dst_stages, dst_access);
  b.buffer = buffer;
  b.size = VK_WHOLE_SIZE;
  return b;
}

VkImageMemoryBarrier2 whole_image_barrier(VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags2 src_stages,
                                          VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages,
                                          VkAccessFlags2 dst_access, VkImageLayout from, VkImageLayout to) {
  auto b = scoped_barrier<VkImageMemoryBarrier2>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2, src_stages, src_access,
                                                 dst_stages, dst_access);
  b.oldLayout = from;
  b.newLayout = to;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  return b;
}

void record_barriers(VkCommandBuffer cmd, const std::vector<VkImageMemoryBarrier2>& images,
                     const std::vector<VkBufferMemoryBarrier2>& buffers) {
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = uint32_t(images.size());
  dep.pImageMemoryBarriers = images.data();
  dep.bufferMemoryBarrierCount = uint32_t(buffers.size());
  dep.pBufferMemoryBarriers = buffers.data();
  vkCmdPipelineBarrier2(cmd, &dep);
}

void host_read_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  b.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  b.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  b.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void buffer_barrier(VkCommandBuffer cmd, const Buffer& buffer, VkPipelineStageFlags2 src_stages,
                    VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stages, VkAccessFlags2 dst_access) {
  record_barriers(cmd, {}, {whole_buffer_barrier(buffer.handle(), src_stages, src_access, dst_stages, dst_access)});
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)),
      buffer_(std::exchange(o.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)),
      mapped_(std::exchange(o.mapped_, nullptr)),
      size_(std::exchange(o.size_, 0)) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    mapped_ = std::exchange(o.mapped_, nullptr);
    size_ = std::exchange(o.size_, 0);
  }
  return *this;
}

void Buffer::release() noexcept {
  if (!ctx_) return;
  // Freeing mapped memory unmaps it implicitly; the buffer goes first as it is bound to that memory.
  if (buffer_) vkDestroyBuffer(ctx_->device(), buffer_, nullptr);
  if (memory_) vkFreeMemory(ctx_->device(), memory_, nullptr);
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

// ---- Image ----

Image::Image(Context& ctx, vrg::Format format, vrg::Extent extent, VkImageUsageFlags usage, std::string_view name)
    : ctx_(&ctx), name_(name), format_(format), extent_(extent), usage_(usage) {
  const std::string what = "image '" + name_ + "' (" + std::string(vrg::format_name(format)) + ", " +
                           vrg::extent_string(extent) + ", " + image_usage_string(usage) + ")";
  if (extent.width == 0 || extent.height == 0) throw vrg::InputError(what + ": the image is empty");
  VkImageFormatProperties limits{};
  VkResult r = vkGetPhysicalDeviceImageFormatProperties(ctx.physical_device(), vk_format(), VK_IMAGE_TYPE_2D,
                                                        VK_IMAGE_TILING_OPTIMAL, usage, 0, &limits);
  if (r == VK_ERROR_FORMAT_NOT_SUPPORTED)
    throw vrg::RuntimeFailure(what + ": this format and usage are not supported by " +
                              std::string(ctx.properties().deviceName));
  VK_CHECK(r);
  if (extent.width > limits.maxExtent.width || extent.height > limits.maxExtent.height)
    throw vrg::InputError(what + ": larger than the device's maximum of " +
                          vrg::extent_string({limits.maxExtent.width, limits.maxExtent.height}) + " on " +
                          std::string(ctx.properties().deviceName));

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = vk_format();
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(ctx.device(), &info, nullptr, &image_));
  try {
    ctx.name(image_, VK_OBJECT_TYPE_IMAGE, name_);
  } catch (...) {
    release();
    throw;
  }
  vkGetImageMemoryRequirements(ctx.device(), image_, &requirements_);
}

Image::~Image() { release(); }

Image::Image(Image&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)),
      name_(std::move(o.name_)),
      format_(o.format_),
      extent_(o.extent_),
      usage_(o.usage_),
      image_(std::exchange(o.image_, VK_NULL_HANDLE)),
      view_(std::exchange(o.view_, VK_NULL_HANDLE)),
      own_memory_(std::exchange(o.own_memory_, VK_NULL_HANDLE)),
      requirements_(o.requirements_),
      bound_(std::exchange(o.bound_, false)),
      owns_image_(o.owns_image_) {}

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    name_ = std::move(o.name_);
    format_ = o.format_;
    extent_ = o.extent_;
    usage_ = o.usage_;
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    own_memory_ = std::exchange(o.own_memory_, VK_NULL_HANDLE);
    requirements_ = o.requirements_;
    bound_ = std::exchange(o.bound_, false);
    owns_image_ = o.owns_image_;
  }
  return *this;
}

Image Image::wrap(Context& ctx, VkImage image, vrg::Format format, vrg::Extent extent, VkImageUsageFlags usage,
                  std::string_view name) {
  Image img;
  img.ctx_ = &ctx;
  img.name_ = name;
  img.format_ = format;
  img.extent_ = extent;
  img.usage_ = usage;
  img.image_ = image;
  img.owns_image_ = false;
  img.bound_ = true;
  if (usage & kViewUsages) img.create_view();
  return img;
}

void Image::release() noexcept {
  if (!ctx_) return;
  if (view_) vkDestroyImageView(ctx_->device(), view_, nullptr);
  if (image_ && owns_image_) vkDestroyImage(ctx_->device(), image_, nullptr);
  if (own_memory_) vkFreeMemory(ctx_->device(), own_memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  own_memory_ = VK_NULL_HANDLE;
  bound_ = false;
}

VkFormat Image::vk_format() const { return to_vk_format(format_); }

VkImageAspectFlags Image::aspect() const { return format_aspect(format_); }

VkImageView Image::view() const {
  if (!view_)
    throw vrg::RuntimeFailure("image '" + name_ + "' has no view: " +
                              (bound_ ? "its usage (" + image_usage_string(usage_) + ") allows none"
                                      : std::string("no memory is bound to it yet")));
  return view_;
}

void Image::bind(VkDeviceMemory memory, VkDeviceSize offset) {
  if (bound_) throw vrg::RuntimeFailure("image '" + name_ + "' is already bound to memory");
  VK_CHECK(vkBindImageMemory(ctx_->device(), image_, memory, offset));
  bound_ = true;
  if (usage_ & kViewUsages) create_view();
}

void Image::create_view() {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image_;
  info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  info.format = vk_format();
  info.subresourceRange = {aspect(), 0, 1, 0, 1};
  VK_CHECK(vkCreateImageView(ctx_->device(), &info, nullptr, &view_));
  ctx_->name(view_, VK_OBJECT_TYPE_IMAGE_VIEW, name_ + " view");
}

void Image::allocate_own_memory() {
  if (bound_) throw vrg::RuntimeFailure("image '" + name_ + "' is already bound to memory");
  uint32_t type = ctx_->find_memory_type(requirements_.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  own_memory_ = allocate(*ctx_, requirements_.size, type, name_ + " memory");
  bind(own_memory_, 0);
}

// ---- MemoryBlock ----

MemoryBlock::MemoryBlock(Context& ctx, VkDeviceSize size, uint32_t type_bits, std::string_view name)
    : ctx_(&ctx), size_(size) {
  const std::string n(name);
  if (size == 0) throw vrg::RuntimeFailure("memory block '" + n + "': size 0");
  if (type_bits == 0)
    throw vrg::RuntimeFailure("memory block '" + n + "': the images placed in it have no memory type in common");
  memory_ = allocate(ctx, size, ctx.find_memory_type(type_bits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT), n);
}

MemoryBlock::~MemoryBlock() { release(); }

MemoryBlock::MemoryBlock(MemoryBlock&& o) noexcept
    : ctx_(std::exchange(o.ctx_, nullptr)),
      memory_(std::exchange(o.memory_, VK_NULL_HANDLE)),
      size_(std::exchange(o.size_, 0)) {}

MemoryBlock& MemoryBlock::operator=(MemoryBlock&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = std::exchange(o.ctx_, nullptr);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(o.size_, 0);
  }
  return *this;
}

void MemoryBlock::release() noexcept {
  if (ctx_ && memory_) vkFreeMemory(ctx_->device(), memory_, nullptr);
  memory_ = VK_NULL_HANDLE;
}

}  // namespace vrg::gpu
