// Pose sources over a recording (docs/tracking.md, replay). ReplayPoseSource is deterministic, for offline
// rendering: pose_at(t) feeds every report with a time <= t (the recording's clock, 0 at its first report) through
// the same PoseTracker a live device uses, then predicts to t; the same file gives bit-identical poses every time.
// PacedReplayPoseSource is the thin real-time layer over it.
#pragma once

#include <optional>

#include "tracking/pose_source.hpp"
#include "tracking/pose_tracker.hpp"
#include "tracking/recording.hpp"

namespace vrg::tracking {

class ReplayPoseSource : public PoseSource {
 public:
  ReplayPoseSource(Recording recording, const PoseSourceOptions& options);

  // Times must not go back; one that does restarts the replay from the first report (and calls the observers
  // again), so the answer is still the one a fresh replay gives.
  std::optional<TrackedPose> pose_at(double t_s) override;
  // What a live device knows at `known_s` (<= t_s): the reports up to it, predicted to t_s.
  std::optional<TrackedPose> pose_at(double t_s, double known_s);
  PoseStats stats() const override;
  const SourceInfo& info() const override { return info_; }
  const Recording& recording() const { return recording_; }

 private:
  void restart();

  Recording recording_;
  PoseSourceOptions options_;
  std::optional<SensorProtocol> protocol_;
  SourceInfo info_;
  std::optional<PoseTracker> tracker_;
  size_t next_ = 0;
  double fed_until_s_ = 0;
};

// A replay in real time, as if the device were live: t = 0 of the recording is the clock's time at open, and times
// in and out of pose_at are the clock's (the observers still see the recording's own clock). Only the reports up to
// the clock's now are known; a later time is a prediction, as for a live device.
class PacedReplayPoseSource : public PoseSource {
 public:
  PacedReplayPoseSource(Recording recording, const PoseSourceOptions& options, const Clock& clock);

  std::optional<TrackedPose> pose_at(double t_s) override;
  PoseStats stats() const override { return replay_.stats(); }
  const SourceInfo& info() const override { return replay_.info(); }

 private:
  ReplayPoseSource replay_;
  const Clock& clock_;
  double start_s_;
};

}  // namespace vrg::tracking
