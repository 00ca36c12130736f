#include "tracking/live_pose_source.hpp"

namespace vrg::tracking {

LivePoseSource::LivePoseSource(std::unique_ptr<SensorStream> stream, std::optional<SensorProtocol> protocol,
                               SourceInfo info, const PoseSourceOptions& options)
    : stream_(std::move(stream)), info_(std::move(info)), tracker_(protocol, options) {
  info_.live = true;
  info_.features = stream_->features();
  drained_.reserve(options.stream.queue_reports);
}

std::optional<TrackedPose> LivePoseSource::pose_at(double t_s) {
  // Whether the reader had ended is read before draining, so the reports it queued before ending are all in.
  const bool ended = stream_->ended();
  drained_.clear();
  stream_->drain(drained_);
  for (const RawReport& r : drained_) tracker_.ingest(r.host_time_s, r.view());
  drained_after_end_ = drained_after_end_ || ended;
  return tracker_.pose_at(t_s);
}

PoseStats LivePoseSource::stats() const {
  PoseStats s = tracker_.stats();
  const StreamStats st = stream_->stats();
  s.dropped_reports = st.dropped.reports;
  s.dropped_samples = st.dropped.samples;
  s.keep_alives_sent = st.keep_alives_sent;
  s.keep_alive_failures = st.keep_alive_failures;
  s.ended = drained_after_end_;
  if (s.ended) s.end_message = stream_->end_message();
  return s;
}

}  // namespace vrg::tracking
