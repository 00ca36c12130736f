// A pose source over a live stream (docs/tracking.md, pose sources): each pose_at drains what the reader thread
// queued and feeds it through the PoseTracker on the caller's thread.
#pragma once

#include <memory>
#include <vector>

#include "tracking/pose_source.hpp"
#include "tracking/pose_tracker.hpp"
#include "tracking/sensor_stream.hpp"

namespace vrg::tracking {

class LivePoseSource : public PoseSource {
 public:
  LivePoseSource(std::unique_ptr<SensorStream> stream, std::optional<SensorProtocol> protocol, SourceInfo info,
                 const PoseSourceOptions& options);

  std::optional<TrackedPose> pose_at(double t_s) override;
  PoseStats stats() const override;
  const SourceInfo& info() const override { return info_; }

 private:
  std::unique_ptr<SensorStream> stream_;
  SourceInfo info_;
  PoseTracker tracker_;
  std::vector<RawReport> drained_;  // reused: nothing is allocated per frame once it has grown
  bool drained_after_end_ = false;
};

}  // namespace vrg::tracking
