#include "bench_throughput.hpp"

#include <algorithm>
#include <chrono>

namespace vrg::tool {

std::vector<ThroughputResult> measure_throughput(gpu::Context& ctx, const graph::Plan& plan,
                                                 const std::map<std::string, io::ImageF>& inputs,
                                                 const graph::FrameSource& source, int frames, int warmup,
                                                 int max_in_flight, const std::vector<graph::Recording>& recordings,
                                                 int block) {
  using Clock = std::chrono::steady_clock;
  graph::ExecutorOptions options;
  options.frames_in_flight = max_in_flight;
  options.step_timing = graph::StepTiming::none;
  graph::Executor ex(ctx, plan, options);
  ex.upload_inputs(inputs);
  // One configuration per (recording, in flight), measured in turn block by block.
  std::vector<ThroughputResult> out;
  for (graph::Recording r : recordings)
    for (int n = 1; n <= max_in_flight; ++n) out.push_back({n, r});
  std::vector<std::vector<double>> periods(out.size());
  std::vector<int> recorded(out.size(), 0), collected(out.size(), 0);
  // Untimed, so that no configuration's figures hold what the first frames cost (recording every slot, first
  // allocations): that used to land on the first configuration alone.
  for (const ThroughputResult& c : out) {
    ex.set_frames_in_flight(c.in_flight);
    ex.set_recording(c.recording);
    for (int k = 0; k < std::max(warmup, c.in_flight); ++k) ex.submit(source.frame(0));
    ex.finish();
  }
  // Every configuration times the same frames of the motion, block by block, so each sees the same views.
  for (int done = 0; done < frames; done += block)
    for (size_t c = 0; c < out.size(); ++c) {
      // The first frames of a block only fill the pipeline (with n in flight, the first n submissions return at
      // once): the periods counted start once it is full, at frame `done`, and so does the recorded share.
      const int fill = out[c].in_flight;
      int completions = 0;
      auto count_recorded = [&](const std::vector<graph::CompletedFrame>& frames_done) {
        for (const graph::CompletedFrame& f : frames_done)
          if (completions++ >= fill) {  // frames complete in the order they were submitted
            recorded[c] += f.timing.recorded;
            ++collected[c];
          }
      };
      ex.finish();  // each block starts from an idle device
      ex.set_frames_in_flight(out[c].in_flight);
      ex.set_recording(out[c].recording);
      Clock::time_point last{};
      const int count = std::min(block, frames - done) + fill;
      for (int k = 0; k < count; ++k) {
        count_recorded(ex.submit(source.frame(std::max<long long>(0, done - fill + k))));
        const Clock::time_point now = Clock::now();
        if (k >= fill) periods[c].push_back(std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
      }
      count_recorded(ex.finish());
    }
  for (size_t c = 0; c < out.size(); ++c) {
    out[c].frame_ms = summarize(periods[c]);
    out[c].fps = out[c].frame_ms.mean > 0 ? 1000.0 / out[c].frame_ms.mean : 0;
    out[c].recorded = double(recorded[c]) / std::max(1, collected[c]);
  }
  return out;
}

}  // namespace vrg::tool
