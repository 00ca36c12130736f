// hmdview's frame statistics (docs/hmdview.md): per frame the host's time, each pass's device time (timestamps on
// a GPU, wall clock on lavapipe), the interval between presents, and the latency from the tracker sample the frame
// used to the return of vkQueuePresentKHR (motion-to-photon as far as software sees it), for the render pose and
// for the late pose the timewarp used. A line a second, a summary at the end, and a CSV of every frame.
#pragma once

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/stats.hpp"
#include "core/stream_summary.hpp"
#include "graph/executor.hpp"
#include "io/temp_file.hpp"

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

// Memory stays bounded however long the run: a frame is kept only until it has been presented and has completed,
// then it goes into the summaries (core/stream_summary.hpp) and, with --stats, out to the CSV as it is written.
class FrameStats {
 public:
  // csv: the --stats file, written as frames finish into a temporary file beside it (io/temp_file.hpp) and put in
  // its place by finish_csv(); "" for none.
  FrameStats(std::vector<std::string> pass_names, double refresh_hz, const std::string& csv = "");
  void presented(const FrameRecord& r);
  // A reloaded graph: the summaries of the passes start again, and the CSV's pass columns, named for the first
  // graph, get the times of passes of the same name.
  void set_pass_names(std::vector<std::string> names);
  void completed(const graph::CompletedFrame& f);  // per-pass times arrive a frame or more later
  void print_second(std::FILE* out);               // a line when a second has passed since the last one
  void print_summary(std::FILE* out) const;
  void finish_csv();                               // atomically: every frame, or nothing
  long long frames() const { return frames_; }
  int missed() const { return missed_; }

 private:
  void finish(FrameRecord& r);  // presented and completed
  std::vector<std::string> pass_names_;
  double refresh_hz_;
  std::map<long long, FrameRecord> open_;          // presented, not yet completed
  std::map<long long, graph::FrameTiming> early_;  // completed before presented (frames timed step by step)
  long long frames_ = 0, first_frame_ = -1;
  double first_t_ = 0, last_t_ = 0;
  int missed_ = 0;
  long long completed_ = 0, recorded_ = 0;  // frames completed, and those whose commands were recorded for them
  StreamSummary interval_, cpu_, latency_, late_latency_;
  std::vector<StreamSummary> pass_;  // by pass of the graph shown now
  // The second being counted: its frames, and the values its line summarizes.
  long long second_frames_ = 0;
  double second_t_ = 0;
  std::vector<double> second_interval_, second_cpu_, second_latency_;
  // --stats
  std::optional<io::TempFile> csv_;
  std::vector<std::string> csv_passes_;  // the header's pass columns
  std::vector<int> csv_column_;          // by pass now shown: its column, or -1
  std::string csv_pending_;              // rows not yet appended
};

}  // namespace vrg::hmdview
