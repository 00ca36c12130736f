#include "tracking/pose_tracker.hpp"

#include <numeric>

#include "tracking/prediction.hpp"

namespace vrg::tracking {

uint64_t PoseStats::rejected() const {
  return std::accumulate(rejected_by_reason.begin(), rejected_by_reason.end(), uint64_t(0));
}

PoseTracker::PoseTracker(std::optional<SensorProtocol> protocol, const PoseSourceOptions& options)
    : options_(options), decoder_(protocol, options.decoder), filter_(options.fusion) {}

void PoseTracker::ingest(double host_time_s, std::span<const uint8_t> bytes) {
  if (options_.on_report) options_.on_report(host_time_s, bytes);
  const DecodedReport d = decoder_.decode(bytes);
  if (!d.ok()) return;
  if (d.resynced) {
    host_time_.reset();
    filter_.restart_time();
    rate_window_start_s_.reset();
  }
  host_time_.observe(d.last_time_s(), host_time_s);
  for (int i = 0; i < d.sample_count; ++i) {
    const ImuSample& s = d.samples[size_t(i)];
    filter_.update(s);
    count_rate(s.device_time_s);
    TrackedPose p;
    p.orientation = filter_.orientation();
    p.angular_velocity_rad_s = filter_.angular_velocity_rad_s();
    p.sample_time_s = host_time_.to_host(s.device_time_s);
    p.predicted_for_s = p.sample_time_s;
    p.sample_index = ++samples_;
    latest_ = p;
    if (options_.on_sample) options_.on_sample(p);
  }
}

void PoseTracker::count_rate(double device_time_s) {
  if (!rate_window_start_s_) {
    rate_window_start_s_ = device_time_s;
    rate_window_samples_ = 0;
    return;
  }
  ++rate_window_samples_;
  const double elapsed_s = device_time_s - *rate_window_start_s_;
  // Until a whole second has been seen, the rate so far.
  if (elapsed_s > 0 && (!rate_window_full_ || elapsed_s >= 1.0)) rate_hz_ = double(rate_window_samples_) / elapsed_s;
  if (elapsed_s >= 1.0) {
    rate_window_full_ = true;
    rate_window_start_s_ = device_time_s;
    rate_window_samples_ = 0;
  }
}

std::optional<TrackedPose> PoseTracker::pose_at(double t_s) const {
  if (!latest_) return std::nullopt;
  return predict_pose(*latest_, t_s, options_.prediction_horizon_s);
}

PoseStats PoseTracker::stats() const {
  PoseStats s;
  const DecoderStats& d = decoder_.stats();
  s.reports = d.reports;
  s.samples = samples_;
  s.rejected_by_reason = d.rejected;
  s.device_lost_samples = d.lost_samples;
  s.timestamp_resyncs = d.resyncs;
  s.rate_hz = rate_hz_;
  s.gyro_bias_rad_s = filter_.gyro_bias_rad_s();
  s.still = filter_.still();
  return s;
}

}  // namespace vrg::tracking
