// Reports in, fused poses out: the decoder, the fusion and the device-to-host time map (docs/tracking.md, pose
// sources). Live devices and replays both feed their reports through one PoseTracker, so a replay gives what the
// device would have.
#pragma once

#include <optional>
#include <span>

#include "tracking/fusion.hpp"
#include "tracking/host_time_map.hpp"
#include "tracking/pose_source.hpp"
#include "tracking/sensor_decoder.hpp"

namespace vrg::tracking {

class PoseTracker {
 public:
  PoseTracker(std::optional<SensorProtocol> protocol, const PoseSourceOptions& options);

  void ingest(double host_time_s, std::span<const uint8_t> bytes);

  // The pose of the latest sample, and that pose predicted for t_s within the horizon.
  const std::optional<TrackedPose>& latest() const { return latest_; }
  std::optional<TrackedPose> pose_at(double t_s) const;
  // The decoder's and the filter's share of the stats.
  PoseStats stats() const;

 private:
  void count_rate(double device_time_s);

  PoseSourceOptions options_;
  SensorDecoder decoder_;
  OrientationFilter filter_;
  HostTimeMap host_time_;
  std::optional<TrackedPose> latest_;
  uint64_t samples_ = 0;
  std::optional<double> rate_window_start_s_;
  bool rate_window_full_ = false;
  uint64_t rate_window_samples_ = 0;
  double rate_hz_ = 0;
};

}  // namespace vrg::tracking
