// From report bytes to time-stamped IMU samples (docs/tracking.md, timestamps and rejections): the parser, the
// timestamp unwrapping, the checks that compare a report with the one before it, and the counts of everything
// rejected. Live devices and replays both decode through here.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include <glm/vec3.hpp>

#include "tracking/rift_reports.hpp"
#include "tracking/timestamp_unwrap.hpp"

namespace vrg::tracking {

struct ImuSample {
  double device_time_s = 0;  // on the device's clock (unwrapped stamps)
  glm::dvec3 accel_m_s2{0};
  glm::dvec3 gyro_rad_s{0};
  glm::dvec3 magnetometer_gauss{0};
  double temperature_c = 0;
};

struct DecodedReport {
  std::optional<Rejection> rejection;
  int sample_count = 0;
  std::array<ImuSample, 3> samples{};  // oldest first
  int lost_samples = 0;  // samples the count byte claims beyond the report's slots: the device dropped them
  bool resynced = false;  // the device clock restarted here: times before do not compare with times after
  bool ok() const { return !rejection; }
  double last_time_s() const { return samples[size_t(sample_count - 1)].device_time_s; }
};

struct DecoderLimits {
  double max_forward_jump_s = 1.0;  // a later stamp further ahead than this is rejected
  // After this many consecutive reports rejected for their timestamp, the device clock is taken to have
  // restarted and the report starts a new count (so a reset device is followed again).
  int resync_after = 8;
};

struct DecoderStats {
  uint64_t reports = 0;  // every report decoded
  uint64_t samples = 0;  // samples of accepted reports
  uint64_t lost_samples = 0;
  uint64_t resyncs = 0;
  std::array<uint64_t, kRejectReasonCount> rejected{};
  uint64_t rejected_total() const;
};

class SensorDecoder {
 public:
  // protocol: from the product id when known; otherwise the first sensor report (id 1 or 11) decides.
  explicit SensorDecoder(std::optional<SensorProtocol> protocol, DecoderLimits limits = {});

  DecodedReport decode(std::span<const uint8_t> bytes);

  const DecoderStats& stats() const { return stats_; }
  std::optional<SensorProtocol> protocol() const { return protocol_; }

 private:
  DecodedReport reject(Rejection r);
  std::optional<Rejection> check_time(const SensorReport& r) const;

  std::optional<SensorProtocol> protocol_;
  DecoderLimits limits_;
  TimestampUnwrapper unwrap_{32};
  int time_rejections_in_a_row_ = 0;
  DecoderStats stats_;
};

}  // namespace vrg::tracking
