// hmdview's frame statistics (docs/hmdview.md): per frame the host's time, each pass's device time (timestamps on
// a GPU, wall clock on lavapipe), the interval between presents, and the latency from the tracker sample the frame
// used to the return of vkQueuePresentKHR (motion-to-photon as far as software sees it), for the render pose and
// for the late pose the timewarp used. A line a second, a summary at the end, and a CSV of every frame.
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/stats.hpp"
#include "graph/executor.hpp"

namespace vrg::hmdview {

struct FrameRecord {
  long long frame = 0;
  double t_s = 0;                 // present return, seconds from the first frame
  double sample_s = NAN;          // when the render pose's tracker sample was taken (same clock); NaN on a frame clock
  double cpu_ms = NAN;            // the host's work for the frame, waits excluded (filled when it completes)
  double interval_ms = 0;         // since the previous present returned
  double latency_ms = NAN;        // render pose's sample to present return; NaN on a frame clock
  double late_latency_ms = NAN;   // the timewarp's pose sample to present return
  std::vector<double> pass_ms;    // by plan pass, filled when the frame completes
};

class FrameStats {
 public:
  FrameStats(std::vector<std::string> pass_names, double refresh_hz);
  void presented(const FrameRecord& r);
  // A reloaded graph: the frames before it keep no per-pass times, which were another graph's passes.
  void set_pass_names(std::vector<std::string> names);
  void completed(const graph::CompletedFrame& f);  // per-pass times arrive a frame or more later
  void print_second(std::FILE* out);               // a line when a second has passed since the last one
  void print_summary(std::FILE* out) const;
  void write_csv(const std::string& path) const;   // atomically
  size_t frames() const { return records_.size(); }
  int missed() const { return missed_; }

 private:
  std::vector<std::string> pass_names_;
  double refresh_hz_;
  std::vector<FrameRecord> records_;
  std::map<long long, size_t> index_;  // frame -> record, until the frame completes
  std::map<long long, graph::FrameTiming> early_;  // completed before presented (frames timed step by step)
  int missed_ = 0;
  long long completed_ = 0, recorded_ = 0;  // frames completed, and those whose commands were recorded for them
  size_t second_start_ = 0;
  double second_t_ = 0;
};

}  // namespace vrg::hmdview
