// Where the head is, for each frame's expected display time (docs/hmdview.md): a headset tracker (live, or a
// recording replayed in real time), a recording on a frame clock (--as-fast-as-possible: frame i is shown at
// i / refresh seconds of it, so every run shows the same poses), or the mouse. Each pose says when it was measured.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "graph/frame_source.hpp"
#include "tracking/pose_source.hpp"

namespace vrg::hmdview {

class Window;

struct HeadInputOptions {
  std::string tracker;  // auto | replay:FILE | VID:PID | hidraw path; empty with mouse
  bool mouse = false;
  bool as_fast_as_possible = false;  // replay on the frame clock, not in real time
  double prediction_horizon_s = 0.050;
};

class HeadInput {
 public:
  HeadInput(const HeadInputOptions& options, const Window& window);
  // The option checks alone, before any window opens; throws vrg::InputError.
  static void check(const HeadInputOptions& options);
  ~HeadInput();
  // The pose predicted for `display_time_s` (the tracker's clock: steady seconds, or the recording's on the frame
  // clock). Nothing before a tracker's first sample.
  std::optional<graph::ProvidedPose> pose_at(double display_time_s);
  // Frame clock: whether display times are frame / refresh on the recording's clock rather than real time.
  bool frame_clock() const { return frame_clock_; }
  bool ended() const;  // a replay has run out, or a live device went away
  std::string description() const;
  const tracking::PoseSource* source() const { return source_.get(); }

 private:
  HeadInputOptions options_;
  const Window& window_;
  std::unique_ptr<tracking::PoseSource> source_;
  bool frame_clock_ = false;
};

}  // namespace vrg::hmdview
