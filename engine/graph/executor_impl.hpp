// The executor's state, shared by executor.cpp (images, kernels, uploads, readback, imports) and frame_loop.cpp
// (per-frame hooks, recording, submission, collection).
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "gpu/context.hpp"
#include "gpu/resources.hpp"
#include "graph/executor.hpp"
#include "graph/pass_kernel.hpp"

namespace vrg::graph {

using Clock = std::chrono::steady_clock;

// One frame slot: its command buffers (one per segment), the fence of its last submission, and what it holds
// while its frame is in flight.
struct Slot {
  std::vector<VkCommandBuffer> cmds;
  VkFence fence = VK_NULL_HANDLE;
  bool pending = false;
  bool recorded = false;
  std::vector<uint32_t> import_index;  // by Plan::imports: the image its commands were recorded for
  std::vector<std::pair<int, gpu::Buffer>> staging;  // readback_every_frame: per graph output (not imported), by resource
  FrameTiming timing;                  // of its frame in flight
  long long sequence = 0;              // its frame's place in submission order
  Clock::time_point submitted;
};

struct Executor::Impl {
  gpu::Context& ctx;
  const Plan& plan;
  ExecutorOptions options;
  int in_flight_limit;

  std::vector<std::optional<gpu::Image>> images;
  std::vector<gpu::Image*> image_ptrs;
  std::vector<std::optional<gpu::Buffer>> buffers;
  std::vector<gpu::Buffer*> buffer_ptrs;
  std::vector<gpu::MemoryBlock> blocks;
  std::vector<std::vector<gpu::Image>> import_images;  // by Plan::imports: the caller's images, wrapped
  std::vector<KernelContext> contexts;                 // by pass
  std::vector<std::unique_ptr<PassKernel>> kernels;    // by pass

  std::vector<std::vector<int>> segments;  // steps per submission; one segment unless steps are timed by wall clock
  int late_segment = -1;  // the segment that starts with the first late step (timewarp), or -1
  int import_segment = 0;  // the first segment that touches an imported image: it waits on FrameSync::wait
  VkPipelineStageFlags2 import_wait_stages = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;  // in the imports' arrival stages
  std::vector<bool> step_wall_clock;
  bool timestamps = false;  // steps timed by GPU timestamps
  VkQueryPool queries = VK_NULL_HANDLE;  // 2 per step per slot
  std::vector<Slot> slots;
  long long next_frame = 0;
  long long submitted_frames = 0;
  bool read_back = false;
  std::map<std::string, io::ImageF> last_outputs;  // read_output's, without readback_every_frame
  const Slot* last_harvested = nullptr;  // with it: the slot of the last frame harvested, its staging still filled

  Impl(gpu::Context& c, const Plan& p, ExecutorOptions o);
  ~Impl();

  // executor.cpp
  void allocate();
  void wrap_import(size_t i, const ImportedImages& given);
  void build_kernels();
  void create_slots();

  // frame_loop.cpp
  std::vector<CompletedFrame> submit(const FrameInputs& inputs, const FrameSync& sync);
  CompletedFrame collect(Slot& s);  // waits for the slot's fence, then harvests
  CompletedFrame harvest(Slot& s);  // timestamps, per-step times and read-back outputs of a finished frame
  io::ImageF unpack_staged(int resource, const gpu::Buffer& staging) const;  // a read-back output's texels
  std::vector<CompletedFrame> drain(int keep_in_flight);
  void record(Slot& s, int slot);
  void record_frame_end(Slot& s, int slot, VkCommandBuffer cmd);
  void submit_segment(Slot& s, size_t segment, const FrameSync& sync, VkFence fence);
  // Before the late segment: the newest pose into FrameInputs::display_head and the late steps' hooks again.
  void run_late_hooks(const FrameInputs& inputs, int slot);
  Slot* oldest_pending();
};

// The region of a whole-image copy between an image and a tightly packed buffer.
VkBufferImageCopy whole_image(const gpu::Image& img);

}  // namespace vrg::graph
