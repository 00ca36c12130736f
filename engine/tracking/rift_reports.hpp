// Rift sensor reports (docs/tracking.md, report layouts): pure functions of the bytes hidapi returns, report id
// first. A report that cannot be trusted is rejected with its reason, never half parsed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "tracking/rift_models.hpp"

namespace vrg::tracking {

// Why a report was not used. The last two come from comparing its timestamp with the previous report's
// (SensorDecoder); the parsers give the others.
enum class RejectReason : uint8_t {
  wrong_report_id,
  wrong_length,
  sample_count,
  all_zero,
  timestamp_backwards,
  timestamp_jump,
};
inline constexpr int kRejectReasonCount = 6;
const char* reject_reason_name(RejectReason reason);  // "wrong_report_id", ...

struct Rejection {
  RejectReason reason = RejectReason::wrong_report_id;
  std::string detail;  // "report id 5, expected 11 (DK2/CV1 sensor report)"
};

// One IMU sample in the packed units (1e-4 m/s², 1e-4 rad/s), in the headset's frame (docs/tracking.md, axes).
struct PackedImuSample {
  glm::i32vec3 accel{0};
  glm::i32vec3 gyro{0};
};

struct SensorReport {
  SensorProtocol protocol = SensorProtocol::dk2;
  int reported_samples = 0;  // the count byte: samples since the previous report
  int sample_count = 0;      // samples present: reported_samples clamped to the report's slots
  uint32_t timestamp = 0;    // time of the last sample: DK1 ms (16 bits), DK2/CV1 µs (32 bits)
  uint16_t command_id = 0;   // DK1: last command id; DK2/CV1: echo
  uint16_t total_samples = 0;  // DK2/CV1: samples before this report, mod 2^16; DK1: 0
  int16_t temperature_raw = 0;  // 0.01 °C
  std::array<PackedImuSample, 3> samples{};
  glm::i16vec3 magnetometer_raw{0};  // 1e-4 gauss
  // DK2/CV1 only: camera synchronisation, parsed for completeness.
  uint16_t frame_count = 0;
  uint32_t frame_timestamp = 0;
  uint8_t frame_id = 0;
  uint8_t led_pattern_phase = 0;
  uint16_t exposure_count = 0;
  uint32_t exposure_timestamp = 0;

  double temperature_c() const { return temperature_raw * 0.01; }
  glm::dvec3 accel_m_s2(int i) const;
  glm::dvec3 gyro_rad_s(int i) const;
  glm::dvec3 magnetometer_gauss() const;
};

struct ParsedReport {
  std::optional<SensorReport> report;  // set when accepted
  Rejection rejection;                 // meaningful when not
  bool ok() const { return report.has_value(); }
};

// DK1 report 1: 62 or 64 bytes, up to 3 samples.
ParsedReport parse_dk1_report(std::span<const uint8_t> bytes);
// DK2/CV1 report 11: 64 bytes, up to 2 samples.
ParsedReport parse_dk2_report(std::span<const uint8_t> bytes);
ParsedReport parse_sensor_report(SensorProtocol protocol, std::span<const uint8_t> bytes);

uint8_t sensor_report_id(SensorProtocol protocol);  // 1 or 11
int sample_slots(SensorProtocol protocol);          // 3 or 2
int timestamp_bits(SensorProtocol protocol);        // 16 or 32
double timestamp_tick_s(SensorProtocol protocol);   // 1e-3 or 1e-6

// The IMU samples at 1 kHz: the first of n samples in a report is (n - 1) periods older than its timestamp.
inline constexpr double kImuSamplePeriod_s = 1e-3;

// The sample count a report claims, read without parsing it (0 when it is too short to say): a dropped report's
// samples are counted by it.
int claimed_sample_count(std::span<const uint8_t> bytes);

}  // namespace vrg::tracking
