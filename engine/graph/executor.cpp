#include "graph/executor.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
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
  if (r.kind == ResourceKind::input) u |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (r.kind == ResourceKind::output) u |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  return u;
}

// A run of steps recorded into one command buffer. A raster step gets a segment of its own, timed by wall clock,
// because lavapipe's timestamps end before its deferred rasterization does (docs/platform.md).
struct Segment {
  std::vector<int> steps;
  bool wall_clock = false;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
};

}  // namespace

struct Executor::Impl {
  gpu::Context& ctx;
  const Plan& plan;
  std::vector<std::optional<gpu::Image>> images;
  std::vector<gpu::Image*> image_ptrs;
  std::vector<std::optional<gpu::Buffer>> buffers;
  std::vector<gpu::Buffer*> buffer_ptrs;
  std::vector<gpu::MemoryBlock> blocks;
  std::vector<std::unique_ptr<PassKernel>> kernels;
  std::vector<Segment> segments;
  std::vector<bool> step_wall_clock;  // by step: timed by fence wall time (its own segment), else by timestamps
  VkQueryPool queries = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  bool read_back = false;
  long long frame = 0;
  std::map<std::string, io::ImageF> outputs;

  ExecutorOptions options;

  Impl(gpu::Context& c, const Plan& p, ExecutorOptions o) : ctx(c), plan(p), options(o) {}

  ~Impl() {
    const VkDevice dev = ctx.device();
    vkDeviceWaitIdle(dev);
    for (Segment& s : segments)
      if (s.cmd) vkFreeCommandBuffers(dev, ctx.command_pool(), 1, &s.cmd);
    if (queries) vkDestroyQueryPool(dev, queries, nullptr);
    if (fence) vkDestroyFence(dev, fence, nullptr);
    kernels.clear();
    images.clear();
    buffers.clear();
    blocks.clear();
  }

  void allocate() {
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
  }

  void build_kernels() {
    for (const PlannedPass& p : plan.passes) {
      if (!p.pass_type->make_kernel) throw std::logic_error("pass type '" + p.type + "' has no GPU kernel");
      kernels.push_back(p.pass_type->make_kernel());
      kernels.back()->prepare(KernelContext{ctx, plan, p, image_ptrs, buffer_ptrs});
    }
  }

  void record_segments() {
    // On lavapipe compute timestamps read short too, not only raster ones (docs/platform.md): a 266x266 composite
    // dispatch reads 0.03 ms by timestamps and 1.2 ms submit-to-fence, and once anything has been drawn even large
    // dispatches after the first of a submission read a fraction of their time. So on a CPU device every step gets
    // a submission of its own, timed by wall clock (about 0.06 ms of submit and wait each); a GPU records compute
    // steps back to back and times them with timestamps.
    const bool wall_clock_everything = options.wall_clock_all || ctx.is_cpu();
    step_wall_clock.assign(plan.steps.size(), false);
    for (int i = 0; i < int(plan.steps.size()); ++i) {
      const bool raster = plan.steps[size_t(i)].raster || wall_clock_everything;
      if (raster || segments.empty() || segments.back().wall_clock) segments.push_back({{}, raster});
      segments.back().steps.push_back(i);
      step_wall_clock[size_t(i)] = raster;
    }
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = uint32_t(std::max<size_t>(1, 2 * plan.steps.size()));
    VK_CHECK(vkCreateQueryPool(ctx.device(), &qi, nullptr, &queries));
    ctx.name(queries, VK_OBJECT_TYPE_QUERY_POOL, "step timestamps");
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(ctx.device(), &fi, nullptr, &fence));
    ctx.name(fence, VK_OBJECT_TYPE_FENCE, "frame fence");
    for (Segment& s : segments) record(s);
  }

  void record(Segment& s) {
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = ctx.command_pool();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device(), &ai, &s.cmd));
    const PlannedStep& first = plan.steps[size_t(s.steps[0])];
    ctx.name(s.cmd, VK_OBJECT_TYPE_COMMAND_BUFFER, "frame from '" + plan.passes[size_t(first.pass)].name + "'");
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VK_CHECK(vkBeginCommandBuffer(s.cmd, &bi));
    const bool timestamps = ctx.timestamp_valid_bits() > 0 && !s.wall_clock;
    for (int i : s.steps) {
      const PlannedStep& step = plan.steps[size_t(i)];
      const PlannedPass& p = plan.passes[size_t(step.pass)];
      record_barriers(s.cmd, step.barriers, image_ptrs, buffer_ptrs);
      if (timestamps) {
        vkCmdResetQueryPool(s.cmd, queries, uint32_t(2 * i), 2);
        vkCmdWriteTimestamp2(s.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries, uint32_t(2 * i));
      }
      // A labelled region per step, named like the graph, so a capture reads like it.
      ctx.begin_label(s.cmd, (p.step_count > 1 ? p.name + "/" + step.name : p.name) + " (" + p.type + ")");
      kernels[size_t(step.pass)]->record(KernelContext{ctx, plan, p, image_ptrs, buffer_ptrs}, s.cmd, i - p.first_step);
      ctx.end_label(s.cmd);
      if (timestamps) vkCmdWriteTimestamp2(s.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries, uint32_t(2 * i + 1));
    }
    VK_CHECK(vkEndCommandBuffer(s.cmd));
  }

  double submit_and_wait(VkCommandBuffer cmd) {
    VkCommandBufferSubmitInfo ci{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    ci.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &ci;
    const auto t0 = std::chrono::steady_clock::now();
    VK_CHECK(vkQueueSubmit2(ctx.queue(), 1, &si, fence));
    VK_CHECK(vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, 300'000'000'000ull));
    const auto t1 = std::chrono::steady_clock::now();
    VK_CHECK(vkResetFences(ctx.device(), 1, &fence));
    return std::chrono::duration<double, std::milli>(t1 - t0).count();
  }
};

Executor::Executor(gpu::Context& ctx, const Plan& plan, ExecutorOptions options)
    : impl_(std::make_unique<Impl>(ctx, plan, options)) {
  impl_->allocate();
  impl_->build_kernels();
  impl_->record_segments();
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
    staging.emplace_back(m.ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "upload of '" + res.name + "'");
    std::copy(bytes.begin(), bytes.end(), static_cast<uint8_t*>(staging.back().mapped()));
    uploaded.push_back(r);
  }
  m.ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    record_barriers(cmd, m.plan.upload_barriers, m.image_ptrs, m.buffer_ptrs);
    for (size_t i = 0; i < uploaded.size(); ++i) {
      const gpu::Image& img = *m.image_ptrs[size_t(uploaded[i])];
      VkBufferImageCopy region{};
      region.imageSubresource = {img.aspect(), 0, 0, 1};
      region.imageExtent = {img.extent().width, img.extent().height, 1};
      vkCmdCopyBufferToImage(cmd, staging[i].handle(), img.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    }
    record_barriers(cmd, m.plan.setup_barriers, m.image_ptrs, m.buffer_ptrs);
  });
}

FrameTiming Executor::run_frame() {
  Impl& m = *impl_;
  if (m.read_back) throw std::logic_error("run_frame after read_output");
  FrameTiming t;
  t.pass_ms.assign(m.plan.passes.size(), 0.0);
  for (size_t i = 0; i < m.plan.passes.size(); ++i)
    m.kernels[i]->update(KernelContext{m.ctx, m.plan, m.plan.passes[i], m.image_ptrs, m.buffer_ptrs}, m.frame);
  ++m.frame;
  t.step_ms.assign(m.plan.steps.size(), 0.0);
  for (Segment& s : m.segments) {
    const double wall = m.submit_and_wait(s.cmd);
    t.frame_ms += wall;
    if (s.wall_clock) t.step_ms[size_t(s.steps[0])] = wall;
  }
  if (m.ctx.timestamp_valid_bits() > 0 && !m.plan.steps.empty()) {
    const uint64_t mask = m.ctx.timestamp_valid_bits() >= 64 ? ~0ull : (1ull << m.ctx.timestamp_valid_bits()) - 1;
    for (const Segment& s : m.segments) {
      if (s.wall_clock) continue;
      // A segment's steps are consecutive: one read of their begin and end stamps.
      const int first = s.steps.front();
      std::vector<uint64_t> stamps(2 * s.steps.size());
      VK_CHECK(vkGetQueryPoolResults(m.ctx.device(), m.queries, uint32_t(2 * first), uint32_t(stamps.size()),
                                     stamps.size() * sizeof(uint64_t), stamps.data(), sizeof(uint64_t),
                                     VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
      for (int i : s.steps) {
        const size_t k = size_t(2 * (i - first));
        t.step_ms[size_t(i)] = double((stamps[k + 1] - stamps[k]) & mask) * m.ctx.timestamp_period_ns() * 1e-6;
      }
    }
  }
  for (size_t i = 0; i < m.plan.steps.size(); ++i) t.pass_ms[size_t(m.plan.steps[i].pass)] += t.step_ms[i];
  return t;
}

io::ImageF Executor::read_output(const std::string& name) {
  Impl& m = *impl_;
  if (!m.read_back) {
    m.read_back = true;
    std::vector<gpu::Buffer> staging;
    std::vector<int> outs;
    for (const std::string& o : m.plan.outputs) {
      const int r = m.plan.find_resource(o);
      const PlannedResource& res = m.plan.resources[size_t(r)];
      staging.emplace_back(m.ctx, res.bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "readback of '" + o + "'");
      outs.push_back(r);
    }
    m.ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      record_barriers(cmd, m.plan.readback_barriers, m.image_ptrs, m.buffer_ptrs);
      for (size_t i = 0; i < outs.size(); ++i) {
        const gpu::Image& img = *m.image_ptrs[size_t(outs[i])];
        VkBufferImageCopy region{};
        region.imageSubresource = {img.aspect(), 0, 0, 1};
        region.imageExtent = {img.extent().width, img.extent().height, 1};
        vkCmdCopyImageToBuffer(cmd, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging[i].handle(), 1, &region);
      }
    });
    for (size_t i = 0; i < outs.size(); ++i) {
      const PlannedResource& res = m.plan.resources[size_t(outs[i])];
      const auto* p = static_cast<const uint8_t*>(staging[i].mapped());
      m.outputs[res.name] = io::unpack_pixels(std::vector<uint8_t>(p, p + res.bytes), res.format, res.size);
    }
  }
  auto it = m.outputs.find(name);
  if (it == m.outputs.end()) throw std::logic_error("'" + name + "' is not a graph output");
  return it->second;
}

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

}  // namespace vrg::graph
