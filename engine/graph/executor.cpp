// The executor's resources: images and memory blocks as planned, imported images, kernels, frame slots, input
// upload and output readback. The frame loop itself is frame_loop.cpp.
#include "graph/executor.hpp"

#include <algorithm>
#include <stdexcept>

#include "gpu/check.hpp"
#include "graph/executor_impl.hpp"
#include "graph/pass_schema.hpp"
#include "graph/vk_barriers.hpp"
#include "io/pixels.hpp"

namespace vrg::graph {

namespace {

VkImageUsageFlags usage_of(const PlannedResource& r) {
  VkImageUsageFlags u = 0;
  if (r.uses(Use::storage_read) || r.uses(Use::storage_write) || r.uses(Use::storage_read_write))
    u |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (r.uses(Use::sampled_read)) u |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (r.uses(Use::color_attachment)) u |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (r.uses(Use::depth_attachment)) u |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  if (r.kind == ResourceKind::input || r.uses(Use::transfer_write)) u |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (r.kind == ResourceKind::output || r.uses(Use::transfer_read)) u |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  return u;
}

VkImageUsageFlags vk_import_usage(unsigned usage) {
  VkImageUsageFlags u = 0;
  if (usage & import_storage) u |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (usage & import_color_attachment) u |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (usage & import_sampled) u |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (usage & import_transfer_src) u |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (usage & import_transfer_dst) u |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  return u;
}

}  // namespace

VkBufferImageCopy whole_image(const gpu::Image& img) {
  VkBufferImageCopy region{};
  region.imageSubresource = {img.aspect(), 0, 0, 1};
  region.imageExtent = {img.extent().width, img.extent().height, 1};
  return region;
}

Executor::Impl::Impl(gpu::Context& c, const Plan& p, ExecutorOptions o)
    : ctx(c), plan(p), options(std::move(o)), in_flight_limit(std::max(1, options.frames_in_flight)) {
  options.frames_in_flight = in_flight_limit;
}

Executor::Impl::~Impl() {
  const VkDevice dev = ctx.device();
  vkDeviceWaitIdle(dev);
  for (Slot& s : slots) {
    if (!s.cmds.empty()) vkFreeCommandBuffers(dev, ctx.command_pool(), uint32_t(s.cmds.size()), s.cmds.data());
    if (s.fence) vkDestroyFence(dev, s.fence, nullptr);
  }
  slots.clear();
  if (queries) vkDestroyQueryPool(dev, queries, nullptr);
  kernels.clear();
  import_images.clear();
  images.clear();
  buffers.clear();
  blocks.clear();
}

void Executor::Impl::allocate() {
  images.resize(plan.resources.size());
  image_ptrs.assign(plan.resources.size(), nullptr);
  buffers.resize(plan.resources.size());
  buffer_ptrs.assign(plan.resources.size(), nullptr);
  for (size_t i = 0; i < plan.resources.size(); ++i) {
    const PlannedResource& r = plan.resources[i];
    if (r.buffer) {
      VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
      if (r.uses(Use::indirect_read)) usage |= VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
      buffers[i].emplace(ctx, r.bytes, usage, r.name, gpu::BufferMemory::device_local);
      buffer_ptrs[i] = &*buffers[i];
      continue;
    }
    if (r.kind == ResourceKind::imported) continue;  // the caller's images (wrap_import)
    if (r.first_step < 0 && !r.external()) continue;
    images[i].emplace(ctx, r.format, r.size, usage_of(r), r.name);
    image_ptrs[i] = &*images[i];
    if (r.external()) images[i]->allocate_own_memory();
  }
  for (size_t k = 0; k < plan.blocks.size(); ++k) {
    VkDeviceSize size = 0;
    uint32_t bits = ~0u;
    for (int r : plan.blocks[k].resources) {
      const VkMemoryRequirements req = images[size_t(r)]->requirements();
      size = std::max(size, req.size);
      bits &= req.memoryTypeBits;
    }
    if (bits == 0) throw RuntimeFailure("transient images of memory block " + std::to_string(k) +
                                        " have no memory type in common");
    blocks.emplace_back(ctx, size, bits, "transient block " + std::to_string(k));
    for (int r : plan.blocks[k].resources) images[size_t(r)]->bind(blocks.back().handle(), 0);
  }
  import_images.resize(plan.imports.size());
  for (size_t i = 0; i < plan.imports.size(); ++i) {
    const PlannedImport& imp = plan.imports[i];
    auto it = options.imports.find(imp.output);
    if (it != options.imports.end()) {
      wrap_import(i, it->second);
    } else if (imp.converted_by < 0) {
      throw std::logic_error("output '" + imp.output + "' is written directly into the caller's image: give it in "
                             "ExecutorOptions::imports");
    }
  }
}

void Executor::Impl::wrap_import(size_t i, const ImportedImages& given) {
  const PlannedImport& imp = plan.imports[i];
  if (given.images.empty()) throw std::logic_error("no images given for imported output '" + imp.output + "'");
  const PlannedResource& r = plan.resources[size_t(imp.resource)];
  if (imp.converted_by < 0 && (given.images.size() != 1 || !(given.size == r.size)))
    throw std::logic_error("output '" + imp.output + "' is written directly: it takes one image of " +
                           extent_string(r.size));
  import_images[i].clear();
  for (size_t k = 0; k < given.images.size(); ++k)
    import_images[i].push_back(gpu::Image::wrap(ctx, given.images[k], imp.desc.format, given.size,
                                                 vk_import_usage(imp.desc.usage),
                                                 imp.output + " (imported " + std::to_string(k) + ")"));
  image_ptrs[size_t(imp.resource)] = &import_images[i][0];
}

void Executor::Impl::build_kernels() {
  contexts.reserve(plan.passes.size());
  for (const PlannedPass& p : plan.passes)
    contexts.push_back(KernelContext{ctx, plan, p, image_ptrs, buffer_ptrs, options.frames_in_flight});
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const PlannedPass& p = plan.passes[i];
    if (!p.pass_type->make_kernel) throw std::logic_error("pass type '" + p.type + "' has no GPU kernel");
    kernels.push_back(p.pass_type->make_kernel());
    kernels.back()->prepare(contexts[i]);
  }
}

void Executor::Impl::create_slots() {
  const bool per_step_wall_clock = options.step_timing == StepTiming::wall_clock ||
                                   (options.step_timing == StepTiming::automatic && ctx.is_cpu());
  timestamps = !per_step_wall_clock && ctx.timestamp_valid_bits() > 0 &&
               (options.step_timing == StepTiming::automatic || options.step_timing == StepTiming::timestamps);
  step_wall_clock.assign(plan.steps.size(), per_step_wall_clock);
  if (per_step_wall_clock)
    for (int i = 0; i < int(plan.steps.size()); ++i) segments.push_back({i});
  if (!per_step_wall_clock || plan.steps.empty()) {
    // One submission per frame, or two when a late step must wait for the rest of the frame (timewarp).
    segments.assign(1, {});
    for (int i = 0; i < int(plan.steps.size()); ++i) {
      if (plan.steps[size_t(i)].late && !segments.back().empty() && late_segment < 0) {
        late_segment = int(segments.size());
        segments.push_back({});
      }
      segments.back().push_back(i);
    }
  }
  for (size_t g = 0; g < segments.size() && late_segment < 0; ++g)
    if (!segments[g].empty() && plan.steps[size_t(segments[g][0])].late) late_segment = int(g);
  // The caller's image arrives (a swapchain's acquire semaphore) only for the part of the frame that writes it:
  // the eyes render meanwhile.
  import_segment = -1;
  for (size_t g = 0; g < segments.size() && import_segment < 0; ++g)
    for (int i : segments[g])
      for (const StepResourceUse& u : plan.steps[size_t(i)].uses)
        if (plan.resources[size_t(u.resource)].kind == ResourceKind::imported && import_segment < 0) import_segment = int(g);
  if (import_segment < 0) import_segment = 0;
  unsigned arrival = 0;
  for (const PlannedImport& imp : plan.imports) arrival |= imp.arrival_stages;
  if (arrival) import_wait_stages = vk_stages(arrival);
  const int n = options.frames_in_flight;
  if (timestamps) {
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = uint32_t(std::max<size_t>(1, 2 * plan.steps.size() * size_t(n)));
    VK_CHECK(vkCreateQueryPool(ctx.device(), &qi, nullptr, &queries));
    ctx.name(queries, VK_OBJECT_TYPE_QUERY_POOL, "step timestamps");
  }
  slots.resize(size_t(n));
  for (int k = 0; k < n; ++k) {
    Slot& s = slots[size_t(k)];
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(ctx.device(), &fi, nullptr, &s.fence));
    ctx.name(s.fence, VK_OBJECT_TYPE_FENCE, "frame slot " + std::to_string(k));
    s.cmds.resize(segments.size());
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = ctx.command_pool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = uint32_t(s.cmds.size());
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, s.cmds.data()));
    ctx.count_command_buffers(ai.commandBufferCount);
    for (size_t g = 0; g < s.cmds.size(); ++g)
      ctx.name(s.cmds[g], VK_OBJECT_TYPE_COMMAND_BUFFER, "slot " + std::to_string(k) + " segment " + std::to_string(g));
    s.import_index.assign(plan.imports.size(), 0);
    if (plan.readback_every_frame)
      for (const std::string& o : plan.outputs) {
        const int r = plan.find_resource(o);
        if (plan.resources[size_t(r)].kind == ResourceKind::imported) continue;  // the caller reads its own image
        s.staging.emplace_back(r, gpu::Buffer(ctx, plan.resources[size_t(r)].bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              "readback of '" + o + "', slot " + std::to_string(k)));
      }
  }
}

Executor::Executor(gpu::Context& ctx, const Plan& plan, ExecutorOptions options)
    : impl_(std::make_unique<Impl>(ctx, plan, std::move(options))) {
  impl_->allocate();
  impl_->build_kernels();
  impl_->create_slots();
}

Executor::~Executor() = default;

void Executor::upload_inputs(const std::map<std::string, io::ImageF>& inputs) {
  Impl& m = *impl_;
  std::vector<gpu::Buffer> staging;
  std::vector<int> uploaded;
  for (int r = 0; r < int(m.plan.resources.size()); ++r) {
    const PlannedResource& res = m.plan.resources[size_t(r)];
    if (res.kind != ResourceKind::input || res.first_step < 0) continue;
    auto it = inputs.find(res.name);
    if (it == inputs.end()) throw InputError("input '" + res.name + "' is not bound (use --input " + res.name + "=FILE)");
    if (!(it->second.extent() == res.size))
      throw InputError("input '" + res.name + "' is " + extent_string(it->second.extent()) + " but the plan was made for " +
                       extent_string(res.size));
    const std::vector<uint8_t> bytes = io::pack_pixels(it->second, res.format);
    staging.emplace_back(m.ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "upload of '" + res.name + "'",
                         gpu::BufferMemory::upload);
    std::copy(bytes.begin(), bytes.end(), static_cast<uint8_t*>(staging.back().mapped()));
    uploaded.push_back(r);
  }
  m.ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    record_barriers(cmd, m.plan.upload_barriers, m.image_ptrs, m.buffer_ptrs);
    for (size_t i = 0; i < uploaded.size(); ++i) {
      const gpu::Image& img = *m.image_ptrs[size_t(uploaded[i])];
      const VkBufferImageCopy region = whole_image(img);
      vkCmdCopyBufferToImage(cmd, staging[i].handle(), img.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    }
    record_barriers(cmd, m.plan.setup_barriers, m.image_ptrs, m.buffer_ptrs);
  });
}

void Executor::bind_import(const std::string& output, const ImportedImages& images) {
  Impl& m = *impl_;
  for (size_t i = 0; i < m.plan.imports.size(); ++i) {
    if (m.plan.imports[i].output != output) continue;
    if (m.plan.imports[i].converted_by < 0)
      throw std::logic_error("output '" + output + "' is written directly; its image is fixed at construction");
    m.drain(0);
    m.wrap_import(i, images);
    for (Slot& s : m.slots) s.recorded = false;
    return;
  }
  throw std::logic_error("'" + output + "' is not an imported output of the plan");
}

io::ImageF Executor::Impl::unpack_staged(int resource, const gpu::Buffer& staging) const {
  const PlannedResource& res = plan.resources[size_t(resource)];
  return io::unpack_pixels({static_cast<const uint8_t*>(staging.mapped()), size_t(res.bytes)}, res.format, res.size);
}

io::ImageF Executor::read_output(const std::string& name) {
  Impl& m = *impl_;
  m.drain(0);
  if (m.plan.readback_every_frame) {
    if (m.last_harvested)
      for (const auto& [r, buffer] : m.last_harvested->staging)
        if (m.plan.resources[size_t(r)].name == name) return m.unpack_staged(r, buffer);
    throw std::logic_error("'" + name + "' is not a graph output read back, or no frame ran");
  }
  if (!m.read_back) {
    m.read_back = true;
    std::vector<gpu::Buffer> staging;
    std::vector<int> outs;
    for (const std::string& o : m.plan.outputs) {
      const int r = m.plan.find_resource(o);
      const PlannedResource& res = m.plan.resources[size_t(r)];
      if (res.kind == ResourceKind::imported) continue;  // the caller reads its own image
      staging.emplace_back(m.ctx, res.bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "readback of '" + o + "'");
      outs.push_back(r);
    }
    m.ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      record_barriers(cmd, m.plan.readback_barriers, m.image_ptrs, m.buffer_ptrs);
      for (size_t i = 0; i < outs.size(); ++i) {
        const gpu::Image& img = *m.image_ptrs[size_t(outs[i])];
        const VkBufferImageCopy region = whole_image(img);
        vkCmdCopyImageToBuffer(cmd, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging[i].handle(), 1, &region);
      }
      gpu::host_read_barrier(cmd);
    });
    for (size_t i = 0; i < outs.size(); ++i)
      m.last_outputs[m.plan.resources[size_t(outs[i])].name] = m.unpack_staged(outs[i], staging[i]);
  }
  auto it = m.last_outputs.find(name);
  if (it == m.last_outputs.end()) throw std::logic_error("'" + name + "' is not a graph output read back");
  return it->second;
}

bool Executor::steps_timed() const { return impl_->options.step_timing != StepTiming::none; }

bool Executor::timed_by_wall_clock(int pass) const {
  const PlannedPass& p = impl_->plan.passes[size_t(pass)];
  for (int k = 0; k < p.step_count; ++k)
    if (step_timed_by_wall_clock(p.first_step + k)) return true;
  return false;
}

bool Executor::step_timed_by_wall_clock(int step) const { return impl_->step_wall_clock[size_t(step)]; }

uint64_t Executor::bytes_of(int resource) const {
  if (const auto& buf = impl_->buffers[size_t(resource)]) return buf->size();
  const auto& img = impl_->images[size_t(resource)];
  return img ? img->requirements().size : 0;
}

std::vector<std::pair<std::string, double>> Executor::pass_counters(int pass) const {
  return impl_->kernels[size_t(pass)]->counters();
}

void Executor::set_frames_in_flight(int n) {
  if (n < 1 || n > impl_->options.frames_in_flight)
    throw std::logic_error("frames in flight must be 1 to " + std::to_string(impl_->options.frames_in_flight));
  impl_->in_flight_limit = n;
}

int Executor::frames_in_flight() const { return impl_->in_flight_limit; }

void Executor::set_recording(Recording r) { impl_->options.recording = r; }

}  // namespace vrg::graph
