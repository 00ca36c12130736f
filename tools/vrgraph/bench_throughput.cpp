#include "bench_throughput.hpp"

#include <algorithm>
#include <chrono>

namespace vrg::tool {

std::vector<ThroughputResult> measure_throughput(gpu::Context& ctx, const graph::Plan& plan,
                                                 const std::map<std::string, io::ImageF>& inputs,
                                                 const graph::FrameSource& source, int frames, int max_in_flight,
                                                 graph::Recording recording, int block) {
  using Clock = std::chrono::steady_clock;
  graph::ExecutorOptions options;
  options.frames_in_flight = max_in_flight;
  options.recording = recording;
  options.step_timing = graph::StepTiming::none;
  graph::Executor ex(ctx, plan, options);
  ex.upload_inputs(inputs);
  std::vector<std::vector<double>> periods(static_cast<size_t>(max_in_flight));
  std::vector<double> busy_ms(size_t(max_in_flight), 0.0);
  std::vector<int> recorded(size_t(max_in_flight), 0), counted(size_t(max_in_flight), 0);
  long long index = 0;
  for (int done = 0; done < frames; done += block)
    for (int n = 1; n <= max_in_flight; ++n) {
      ex.finish();  // each block starts from an idle device
      ex.set_frames_in_flight(n);
      Clock::time_point last{};
      const int count = std::min(block, frames - done) + 1;  // the block's first frame only starts the clock
      for (int k = 0; k < count; ++k) {
        for (const graph::CompletedFrame& f : ex.submit(source.frame(index++))) recorded[size_t(n - 1)] += f.timing.recorded;
        const Clock::time_point now = Clock::now();
        if (k > 0) {
          const double ms = std::chrono::duration<double, std::milli>(now - last).count();
          periods[size_t(n - 1)].push_back(ms);
          busy_ms[size_t(n - 1)] += ms;
          ++counted[size_t(n - 1)];
        }
        last = now;
      }
    }
  ex.finish();
  std::vector<ThroughputResult> out;
  for (int n = 1; n <= max_in_flight; ++n) {
    ThroughputResult r;
    r.in_flight = n;
    r.frame_ms = summarize(periods[size_t(n - 1)]);
    r.fps = busy_ms[size_t(n - 1)] > 0 ? 1000.0 * counted[size_t(n - 1)] / busy_ms[size_t(n - 1)] : 0;
    r.recorded = double(recorded[size_t(n - 1)]) / std::max(1, counted[size_t(n - 1)]);
    out.push_back(r);
  }
  return out;
}

}  // namespace vrg::tool
