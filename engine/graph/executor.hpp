// Runs a compiled plan frame after frame (docs/live.md): allocates its images once (transient ones aliased into the
// planned memory blocks), builds each pass's kernel, and then, per frame, hands every pass the frame's inputs
// (head pose, gaze, time), records the frame's commands when they changed, submits them and collects the frames
// that completed. Several frames may be in flight; nothing is allocated and no pipeline is created after the
// first frame. Graph outputs may be images the caller owns (a swapchain's), bound per frame.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "graph/frame_inputs.hpp"
#include "graph/plan.hpp"
#include "io/image.hpp"

namespace vrg::gpu {
class Context;
}

namespace vrg::graph {

struct FrameTiming {
  long long frame = -1;
  std::vector<double> pass_ms;  // by plan pass index: the sum of its steps (empty when steps were not timed)
  std::vector<double> step_ms;  // by plan step index (empty when steps were not timed)
  double frame_ms = 0;          // submit to completion as the host saw it (exact with one frame in flight)
  double cpu_ms = 0;            // the host's work for the frame: hooks, recording where needed, submission
  bool recorded = false;        // its command buffers were recorded for it, not reused
};

struct CompletedFrame {
  FrameTiming timing;
  std::map<std::string, io::ImageF> outputs;  // with Plan::readback_every_frame
};

// How steps are timed. automatic: GPU timestamps on a GPU (read back when the frame completes, a frame or more
// later, never by stalling), wall clock per step on a CPU device, where timestamps end before lavapipe's deferred
// work does (docs/platform.md). wall_clock: every step a submission of its own, waited for (serialises frames).
// none: one submission per frame, no per-step times. timestamps: GPU timestamps on any device (on lavapipe they
// read short, docs/platform.md; for testing the timestamp path there).
enum class StepTiming { none, automatic, wall_clock, timestamps };

// when_changed: each slot's command buffers are recorded once and re-recorded only when a pass's hook says what it
// records changed (or an imported image differs); every_frame: recorded for every frame.
enum class Recording { when_changed, every_frame };

// The caller's images for an imported output (Plan::imports): one for a direct import, a swapchain's for a
// rotating one. They must have the import's format and usage and outlive their binding.
struct ImportedImages {
  std::vector<VkImage> images;
  Extent size;
};

struct ExecutorOptions {
  int frames_in_flight = 2;  // slots: per-frame uniform data and command buffers
  Recording recording = Recording::when_changed;
  StepTiming step_timing = StepTiming::automatic;
  // Images for imports the last pass writes directly: needed before its kernel binds them.
  std::map<std::string, ImportedImages> imports;
};

// What a frame synchronises with outside the graph.
struct FrameSync {
  std::map<std::string, uint32_t> image_index;  // which image of each imported output the frame writes
  VkSemaphore wait = VK_NULL_HANDLE;            // waited for before the imported image is written (acquired)
  VkSemaphore signal = VK_NULL_HANDLE;          // signalled when the frame's work is done (present waits on it)
};

class Executor {
 public:
  Executor(gpu::Context& ctx, const Plan& plan, ExecutorOptions options = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Uploads every input (all must be given, with the planned size) and moves them into their frame state.
  void upload_inputs(const std::map<std::string, io::ImageF>& inputs);

  // Submits frame `inputs.frame` and returns the frames that completed meanwhile (waiting first while as many
  // frames as allowed are in flight).
  std::vector<CompletedFrame> submit(const FrameInputs& inputs, const FrameSync& sync = {});
  // Waits for every frame in flight.
  std::vector<CompletedFrame> finish();
  // Waits for the frame that last used the slot the next submit takes (so what the caller pairs with that slot,
  // such as an acquire semaphore, is free again).
  std::vector<CompletedFrame> free_next_slot();
  int next_slot() const;
  // Submits and waits: the frame's own timing. Without inputs, the next frame index with the default inputs.
  FrameTiming run_frame(const FrameInputs& inputs);
  FrameTiming run_frame();

  // Frames allowed in flight at once, 1 to ExecutorOptions::frames_in_flight (1: each frame waits for the last).
  void set_frames_in_flight(int n);
  int frames_in_flight() const;
  void set_recording(Recording r);  // from the next frame on
  // (Re)binds the images of an imported output written by the conversion step (a recreated swapchain); waits
  // for the frames in flight first.
  void bind_import(const std::string& output, const ImportedImages& images);

  // After the last frame: the output's pixels as floats (4 channels, or 1 for r32f and d32). With
  // readback_every_frame, the last completed frame's.
  io::ImageF read_output(const std::string& name);

  // How a pass is timed: wall clock (every step its own submission) or GPU timestamps; steps_timed is false for
  // StepTiming::none.
  bool steps_timed() const;
  bool timed_by_wall_clock(int pass) const;  // true when any of its steps is
  bool step_timed_by_wall_clock(int step) const;
  uint64_t bytes_of(int resource) const;  // the device's real size of an image
  // What the pass reported of its last frame (PassKernel::counters).
  std::vector<std::pair<std::string, double>> pass_counters(int pass) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrg::graph
