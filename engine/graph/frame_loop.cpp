// The frame loop (docs/live.md): per frame, the pass hooks write the frame's inputs into the slot's storage, the
// slot's command buffers are recorded if anything in them changed, and the frame is submitted; frames complete in
// submission order and are collected when their slot comes round again or when the caller waits.
#include <algorithm>
#include <stdexcept>

#include "gpu/check.hpp"
#include "graph/executor_impl.hpp"
#include "graph/vk_barriers.hpp"
#include "io/pixels.hpp"

namespace vrg::graph {

namespace {

// Anything this slow is a hung device, and the contract forbids hanging.
constexpr uint64_t kFenceTimeoutNs = 300ull * 1000 * 1000 * 1000;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

void wait_fence(gpu::Context& ctx, VkFence fence) {
  const VkResult r = vkWaitForFences(ctx.device(), 1, &fence, VK_TRUE, kFenceTimeoutNs);
  if (r == VK_TIMEOUT) throw RuntimeFailure("a frame did not finish within 300 s (the device hangs)");
  VK_CHECK(r);
  VK_CHECK(vkResetFences(ctx.device(), 1, &fence));
}

}  // namespace

Slot* Executor::Impl::oldest_pending() {
  Slot* oldest = nullptr;
  for (Slot& s : slots)
    if (s.pending && (!oldest || s.sequence < oldest->sequence)) oldest = &s;
  return oldest;
}

std::vector<CompletedFrame> Executor::Impl::drain(int keep_in_flight) {
  std::vector<CompletedFrame> done;
  auto pending = [&] { return int(std::count_if(slots.begin(), slots.end(), [](const Slot& s) { return s.pending; })); };
  while (pending() > keep_in_flight) done.push_back(collect(*oldest_pending()));
  return done;
}

CompletedFrame Executor::Impl::collect(Slot& s) {
  wait_fence(ctx, s.fence);
  s.pending = false;
  s.timing.frame_ms = ms_between(s.submitted, Clock::now());
  return harvest(s);
}

CompletedFrame Executor::Impl::harvest(Slot& s) {
  CompletedFrame done;
  done.timing = s.timing;
  if (timestamps && !plan.steps.empty()) {
    const uint32_t base = uint32_t(2 * plan.steps.size() * size_t(&s - slots.data()));
    std::vector<uint64_t> stamps(2 * plan.steps.size());
    VK_CHECK(vkGetQueryPoolResults(ctx.device(), queries, base, uint32_t(stamps.size()), stamps.size() * sizeof(uint64_t),
                                   stamps.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const uint64_t mask = ctx.timestamp_valid_bits() >= 64 ? ~0ull : (1ull << ctx.timestamp_valid_bits()) - 1;
    done.timing.step_ms.assign(plan.steps.size(), 0.0);
    for (size_t i = 0; i < plan.steps.size(); ++i)
      done.timing.step_ms[i] = double((stamps[2 * i + 1] - stamps[2 * i]) & mask) * ctx.timestamp_period_ns() * 1e-6;
  }
  if (!done.timing.step_ms.empty()) {
    done.timing.pass_ms.assign(plan.passes.size(), 0.0);
    for (size_t i = 0; i < plan.steps.size(); ++i) done.timing.pass_ms[size_t(plan.steps[i].pass)] += done.timing.step_ms[i];
  }
  if (plan.readback_every_frame) {
    for (const auto& [r, buffer] : s.staging) done.outputs[plan.resources[size_t(r)].name] = unpack_staged(r, buffer);
    last_harvested = &s;  // read_output reads its staging again rather than keep a copy of every frame's outputs
  }
  return done;
}

void Executor::Impl::record_frame_end(Slot& s, int, VkCommandBuffer cmd) {
  record_barriers(cmd, plan.frame_end_barriers, image_ptrs, buffer_ptrs);
  if (!plan.readback_every_frame) return;
  record_barriers(cmd, plan.frame_readback_barriers, image_ptrs, buffer_ptrs);
  for (const auto& [r, buffer] : s.staging) {
    const gpu::Image& img = *image_ptrs[size_t(r)];
    const VkBufferImageCopy region = whole_image(img);
    vkCmdCopyImageToBuffer(cmd, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.handle(), 1, &region);
  }
  gpu::host_read_barrier(cmd);
}

void Executor::Impl::record(Slot& s, int slot) {
  const uint32_t query_base = uint32_t(2 * plan.steps.size() * size_t(slot));
  for (size_t g = 0; g < segments.size(); ++g) {
    VkCommandBuffer cmd = s.cmds[g];
    VK_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
    // This segment's own queries only: the frame's other segments write theirs.
    if (timestamps && !segments[g].empty())
      vkCmdResetQueryPool(cmd, queries, query_base + uint32_t(2 * segments[g].front()), uint32_t(2 * segments[g].size()));
    for (int i : segments[g]) {
      const PlannedStep& step = plan.steps[size_t(i)];
      const PlannedPass& p = plan.passes[size_t(step.pass)];
      record_barriers(cmd, step.barriers, image_ptrs, buffer_ptrs);
      if (timestamps)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries, query_base + uint32_t(2 * i));
      // A labelled region per step, named like the graph, so a capture reads like it.
      ctx.begin_label(cmd, (p.step_count > 1 ? p.name + "/" + step.name : p.name) + " (" + p.type + ")");
      step.record(*kernels[size_t(step.pass)], StepRecording{contexts[size_t(step.pass)], cmd, slot});
      ctx.end_label(cmd);
      if (timestamps)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries, query_base + uint32_t(2 * i + 1));
    }
    if (g + 1 == segments.size()) record_frame_end(s, slot, cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
  }
  s.recorded = true;
}

void Executor::Impl::submit_segment(Slot& s, size_t g, const FrameSync& sync, VkFence fence) {
  VkCommandBufferSubmitInfo ci{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  ci.commandBuffer = s.cmds[g];
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = sync.wait;
  wait.stageMask = import_wait_stages;  // the barrier of each imported image's first use chains to it
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = sync.signal;
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &ci;
  if (int(g) == import_segment && sync.wait) {
    si.waitSemaphoreInfoCount = 1;
    si.pWaitSemaphoreInfos = &wait;
  }
  if (g + 1 == segments.size() && sync.signal) {
    si.signalSemaphoreInfoCount = 1;
    si.pSignalSemaphoreInfos = &signal;
  }
  VK_CHECK(vkQueueSubmit2(ctx.queue(), 1, &si, fence));
}

void Executor::Impl::run_late_hooks(const FrameInputs& inputs, int slot) {
  FrameInputs late = inputs;
  late.display_head = inputs.late_head();
  for (int i : segments[size_t(late_segment)]) {
    const PlannedStep& step = plan.steps[size_t(i)];
    if (!step.late || !step.update) continue;
    FrameUpdate u{contexts[size_t(step.pass)], late, slot, submitted_frames};
    step.update(*kernels[size_t(step.pass)], u);  // uniform data only: the commands are recorded already
  }
}

std::vector<CompletedFrame> Executor::Impl::submit(const FrameInputs& inputs, const FrameSync& sync) {
  if (read_back) throw std::logic_error("a frame after read_output");
  const int slot = int(submitted_frames % (long long)slots.size());
  Slot& s = slots[size_t(slot)];
  std::vector<CompletedFrame> done;
  if (s.pending) done.push_back(collect(s));
  for (CompletedFrame& f : drain(in_flight_limit - 1)) done.push_back(std::move(f));
  const Clock::time_point start = Clock::now();

  bool rerecord = !s.recorded || options.recording == Recording::every_frame;
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    FrameUpdate u{contexts[i], inputs, slot, submitted_frames};
    kernels[i]->update(u);
    const PlannedPass& p = plan.passes[i];
    for (int k = 0; k < p.step_count; ++k)
      if (const StepUpdateFn& hook = plan.steps[size_t(p.first_step + k)].update) hook(*kernels[i], u);
    rerecord |= u.rerecord;
  }
  for (size_t i = 0; i < plan.imports.size(); ++i) {
    if (import_images[i].empty()) throw std::logic_error("no image bound for imported output '" + plan.imports[i].output + "'");
    const auto it = sync.image_index.find(plan.imports[i].output);
    const uint32_t index = it == sync.image_index.end() ? 0 : it->second;
    if (index >= import_images[i].size())
      throw std::logic_error("image " + std::to_string(index) + " of imported output '" + plan.imports[i].output +
                             "' is not bound");
    rerecord |= s.import_index[i] != index;
    s.import_index[i] = index;
    image_ptrs[size_t(plan.imports[i].resource)] = &import_images[i][index];
  }
  if (rerecord) record(s, slot);

  s.timing = FrameTiming{};
  s.timing.frame = inputs.frame;
  s.timing.recorded = rerecord;
  const bool wall_clock = !step_wall_clock.empty() && step_wall_clock[0];
  if (wall_clock) {
    // Every step alone, waited for: exact per-step wall time on a CPU device, at the price of frames in flight.
    s.timing.cpu_ms = ms_between(start, Clock::now());
    s.timing.step_ms.assign(plan.steps.size(), 0.0);
    for (size_t g = 0; g < segments.size(); ++g) {
      if (int(g) == late_segment && inputs.late_head) run_late_hooks(inputs, slot);
      const Clock::time_point t0 = Clock::now();
      submit_segment(s, g, sync, s.fence);
      wait_fence(ctx, s.fence);
      const double ms = ms_between(t0, Clock::now());
      if (!segments[g].empty()) s.timing.step_ms[size_t(segments[g][0])] = ms;
      s.timing.frame_ms += ms;
    }
    ++submitted_frames;
    next_frame = inputs.frame + 1;
    done.push_back(harvest(s));
    return done;
  }
  {
    s.submitted = Clock::now();
    double waited_ms = 0;
    for (size_t g = 0; g < segments.size(); ++g) {
      // A segment followed by a late one that waits for it signals the fence; so does the last.
      const bool waited_for = int(g) + 1 == late_segment && inputs.late_head;
      if (int(g) == late_segment && inputs.late_head) {
        // Late latching: the frame so far must finish before the newest pose is read, so its rotation covers
        // all the time the rendering took (that wait is not the host's work).
        if (g > 0) {
          const Clock::time_point w0 = Clock::now();
          wait_fence(ctx, s.fence);
          waited_ms += ms_between(w0, Clock::now());
        }
        run_late_hooks(inputs, slot);
      }
      submit_segment(s, g, sync, waited_for || g + 1 == segments.size() ? s.fence : VK_NULL_HANDLE);
    }
    s.timing.cpu_ms = ms_between(start, Clock::now()) - waited_ms;
  }
  s.pending = true;
  s.sequence = submitted_frames;
  ++submitted_frames;
  next_frame = inputs.frame + 1;
  return done;
}

std::vector<CompletedFrame> Executor::submit(const FrameInputs& inputs, const FrameSync& sync) {
  return impl_->submit(inputs, sync);
}

std::vector<CompletedFrame> Executor::finish() { return impl_->drain(0); }

std::vector<CompletedFrame> Executor::free_next_slot() {
  Slot& s = impl_->slots[size_t(next_slot())];
  std::vector<CompletedFrame> done;
  if (s.pending) done.push_back(impl_->collect(s));
  return done;
}

int Executor::next_slot() const { return int(impl_->submitted_frames % (long long)impl_->slots.size()); }

FrameTiming Executor::run_frame(const FrameInputs& inputs) {
  std::vector<CompletedFrame> done = impl_->submit(inputs, {});
  for (CompletedFrame& f : impl_->drain(0)) done.push_back(std::move(f));
  for (const CompletedFrame& f : done)
    if (f.timing.frame == inputs.frame) return f.timing;
  throw std::logic_error("frame " + std::to_string(inputs.frame) + " did not complete");
}

FrameTiming Executor::run_frame() {
  FrameInputs in;
  in.frame = impl_->next_frame;
  return run_frame(in);
}

}  // namespace vrg::graph
