// The head pose, once per frame (docs/tracking.md, pose sources). A PoseSource turns a headset's reports, live or
// recorded, into the fused orientation predicted for the time a frame is shown.
//
// Conventions: the orientation maps head vectors to the world (+Y up, -Z forward, right-handed; a positive yaw turns
// the head left) and starts with yaw 0 at the first sample. Angular velocity is in rad/s in the head frame. Times are
// seconds: steady_clock seconds for a live device (steady_now_s()), and for a replay the recording's own clock, 0 at
// its first report.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/diagnostics.hpp"
#include "tracking/clock.hpp"
#include "tracking/fusion.hpp"
#include "tracking/hid_device.hpp"
#include "tracking/rift_features.hpp"
#include "tracking/sensor_decoder.hpp"
#include "tracking/sensor_stream.hpp"

namespace vrg::tracking {

struct TrackedPose {
  glm::dquat orientation{1, 0, 0, 0};  // (w, x, y, z)
  glm::dvec3 angular_velocity_rad_s{0};
  double sample_time_s = 0;    // host time of the IMU sample it comes from
  double predicted_for_s = 0;  // the time the orientation is for: sample_time_s plus the prediction
  uint64_t sample_index = 0;   // that sample's number, 1 for the first fused
};

struct PoseStats {
  uint64_t reports = 0;  // decoded, accepted or not
  uint64_t samples = 0;  // fused
  std::array<uint64_t, kRejectReasonCount> rejected_by_reason{};
  uint64_t dropped_reports = 0, dropped_samples = 0;  // a live stream's queue overflowed: the consumer was slow
  uint64_t device_lost_samples = 0;                   // claimed by reports beyond their slots
  uint64_t timestamp_resyncs = 0;
  double rate_hz = 0;  // samples per second of device time, over about the last second
  glm::dvec3 gyro_bias_rad_s{0};
  bool still = false;
  uint64_t keep_alives_sent = 0, keep_alive_failures = 0;
  bool ended = false;       // no more reports will come
  std::string end_message;  // why, for a live device that went away
  uint64_t rejected() const;
};

struct SourceInfo {
  std::string description;  // "Rift DK2 at /dev/hidraw3", "replay of FILE"
  uint16_t vendor_id = 0, product_id = 0;
  std::optional<RiftModel> model;
  bool live = false;
  double duration_s = 0;  // a replay: the time of its last report
  DeviceFeatures features;  // a live device: what it said at open
};

struct PoseSourceOptions {
  FusionParams fusion;
  DecoderLimits decoder;
  StreamOptions stream;
  double prediction_horizon_s = 0.050;
  // "replay:FILE" in real time (PacedReplayPoseSource) rather than on the recording's clock.
  bool pace_replay = false;
  // Called for every fused sample with its pose (not predicted), and for every report before it is decoded; on the
  // thread that calls pose_at.
  std::function<void(const TrackedPose&)> on_sample;
  std::function<void(double host_time_s, std::span<const uint8_t> bytes)> on_report;
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  // Takes in every report up to t_s (a replay: with a time <= t_s; a live device: all read so far) and returns the
  // pose predicted for t_s, clamped to the prediction horizon; nullopt before the first sample.
  virtual std::optional<TrackedPose> pose_at(double t_s) = 0;
  virtual PoseStats stats() const = 0;
  virtual const SourceInfo& info() const = 0;
};

// Nothing to open: no headset (or no device of the ids asked for) is plugged in. A RuntimeFailure to the tools that
// treat it as one; hmdview reports it as a missing headset (exit status 2), distinct from a device that fails.
class DeviceNotFound : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

// spec: "auto" (the first Rift found), "replay:FILE", "VID:PID" (hex, e.g. 2833:0021) or a hidraw path. Throws
// vrg::InputError for a bad spec or a malformed recording (naming file and line), vrg::RuntimeFailure when no device
// is found or it cannot be opened (the message lists the nodes seen and how to grant access). clock must outlive the
// source. hidapi_device.hpp has the overload the tools use.
std::unique_ptr<PoseSource> open_pose_source(const std::string& spec, const PoseSourceOptions& options,
                                             HidBackend& backend, Clock& clock);

}  // namespace vrg::tracking
