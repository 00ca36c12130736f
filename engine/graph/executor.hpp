// Runs a compiled plan: allocates its images (transient ones aliased into the planned memory blocks), builds each
// pass's kernel, records the frame once with the planned barriers, submits it, times every pass, reads outputs back.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "graph/plan.hpp"
#include "io/image.hpp"

namespace vrg::gpu {
class Context;
}

namespace vrg::graph {

struct FrameTiming {
  std::vector<double> pass_ms;  // by plan pass index: the sum of its steps
  std::vector<double> step_ms;  // by plan step index
  double frame_ms = 0;          // wall time, submit to fence
};

struct ExecutorOptions {
  // Time every step by submit-to-fence wall clock, each in a submission of its own, instead of trusting GPU
  // timestamps for compute steps (costs one submit and wait per step, about 0.06 ms on lavapipe).
  bool wall_clock_all = false;
};

class Executor {
 public:
  Executor(gpu::Context& ctx, const Plan& plan, ExecutorOptions options = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // Uploads every input (all must be given, with the planned size) and moves them into their frame state.
  void upload_inputs(const std::map<std::string, io::ImageF>& inputs);
  FrameTiming run_frame();
  // After the last frame: the output's pixels as floats (4 channels, or 1 for r32f and d32).
  io::ImageF read_output(const std::string& name);

  // How a pass is timed: GPU timestamps (compute steps), or fence wall time (raster steps, docs/platform.md).
  bool timed_by_wall_clock(int pass) const;  // true when any of its steps is
  bool step_timed_by_wall_clock(int step) const;
  uint64_t bytes_of(int resource) const;  // the device's real size of an image

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vrg::graph
