#include "tracking/replay_pose_source.hpp"

#include <algorithm>

#include "tracking/rift_models.hpp"

namespace vrg::tracking {

ReplayPoseSource::ReplayPoseSource(Recording recording, const PoseSourceOptions& options)
    : recording_(std::move(recording)), options_(options) {
  const std::optional<RiftModel> model = headset_model(recording_.vendor_id, recording_.product_id);
  if (model) protocol_ = protocol_of(*model);
  info_.description = "replay of " + recording_.path;
  info_.vendor_id = recording_.vendor_id;
  info_.product_id = recording_.product_id;
  info_.model = model;
  info_.duration_s = recording_.duration_s();
  restart();
}

void ReplayPoseSource::restart() {
  tracker_.emplace(protocol_, options_);
  next_ = 0;
  fed_until_s_ = 0;
}

std::optional<TrackedPose> ReplayPoseSource::pose_at(double t_s) { return pose_at(t_s, t_s); }

std::optional<TrackedPose> ReplayPoseSource::pose_at(double t_s, double known_s) {
  known_s = std::min(known_s, t_s);
  if (known_s < fed_until_s_) restart();
  fed_until_s_ = known_s;
  for (; next_ < recording_.reports.size() && recording_.time_s(next_) <= known_s; ++next_)
    tracker_->ingest(recording_.time_s(next_), recording_.reports[next_].bytes);
  return tracker_->pose_at(t_s);
}

PoseStats ReplayPoseSource::stats() const {
  PoseStats s = tracker_->stats();
  s.ended = next_ == recording_.reports.size();
  return s;
}

PacedReplayPoseSource::PacedReplayPoseSource(Recording recording, const PoseSourceOptions& options, const Clock& clock)
    : replay_(std::move(recording), options), clock_(clock), start_s_(clock.now_s()) {}

std::optional<TrackedPose> PacedReplayPoseSource::pose_at(double t_s) {
  std::optional<TrackedPose> p = replay_.pose_at(t_s - start_s_, clock_.now_s() - start_s_);
  if (p) {
    p->sample_time_s += start_s_;
    p->predicted_for_s += start_s_;
  }
  return p;
}

}  // namespace vrg::tracking
