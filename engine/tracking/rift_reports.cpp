#include "tracking/rift_reports.hpp"

#include <algorithm>

#include "tracking/little_endian.hpp"
#include "tracking/packed_vector.hpp"

namespace vrg::tracking {
namespace {


ParsedReport rejected(RejectReason reason, std::string detail) { return {std::nullopt, {reason, std::move(detail)}}; }

// The checks both layouts share, in the order they are reported.
std::optional<ParsedReport> check_frame(std::span<const uint8_t> b, SensorProtocol protocol, size_t short_size) {
  const uint8_t id = sensor_report_id(protocol);
  const size_t full_size = 64;
  if (b.empty()) return rejected(RejectReason::wrong_length, "empty report");
  if (b.size() > 1 && std::all_of(b.begin() + 1, b.end(), [](uint8_t v) { return v == 0; }))
    return rejected(RejectReason::all_zero, "every byte after the report id is zero");
  if (b[0] != id)
    return rejected(RejectReason::wrong_report_id, "report id " + std::to_string(b[0]) + ", expected " +
                                                       std::to_string(id) + " (" + protocol_name(protocol) +
                                                       " sensor report)");
  if (b.size() != full_size && b.size() != short_size) {
    const std::string sizes = short_size == full_size ? "64" : std::to_string(short_size) + " or 64";
    return rejected(RejectReason::wrong_length, std::to_string(b.size()) + " bytes, expected " + sizes);
  }
  return std::nullopt;
}

std::optional<ParsedReport> check_count(int count, SensorProtocol protocol) {
  if (count > 0) return std::nullopt;
  return rejected(RejectReason::sample_count, "sample count 0 (a " + std::string(protocol_name(protocol)) +
                                                  " report carries 1 to " + std::to_string(sample_slots(protocol)) +
                                                  " samples)");
}

void read_samples(std::span<const uint8_t> b, size_t at, SensorReport& r) {
  for (int i = 0; i < r.sample_count; ++i) {
    const size_t base = at + size_t(i) * 16;
    r.samples[size_t(i)].accel = unpack_vector21(b.subspan(base).first<8>());
    r.samples[size_t(i)].gyro = unpack_vector21(b.subspan(base + 8).first<8>());
  }
}

glm::i16vec3 read_magnetometer(std::span<const uint8_t> b, size_t at) {
  return {read_i16(b, at), read_i16(b, at + 2), read_i16(b, at + 4)};
}

}  // namespace

const char* reject_reason_name(RejectReason reason) {
  switch (reason) {
    case RejectReason::wrong_report_id: return "wrong_report_id";
    case RejectReason::wrong_length: return "wrong_length";
    case RejectReason::sample_count: return "sample_count";
    case RejectReason::all_zero: return "all_zero";
    case RejectReason::timestamp_backwards: return "timestamp_backwards";
    case RejectReason::timestamp_jump: return "timestamp_jump";
  }
  return "unknown";
}

glm::dvec3 SensorReport::accel_m_s2(int i) const { return glm::dvec3(samples[size_t(i)].accel) * kPackedUnit; }
glm::dvec3 SensorReport::gyro_rad_s(int i) const { return glm::dvec3(samples[size_t(i)].gyro) * kPackedUnit; }
glm::dvec3 SensorReport::magnetometer_gauss() const { return glm::dvec3(magnetometer_raw) * 1e-4; }

ParsedReport parse_dk1_report(std::span<const uint8_t> b) {
  if (auto bad = check_frame(b, SensorProtocol::dk1, 62)) return *bad;
  SensorReport r;
  r.protocol = SensorProtocol::dk1;
  r.reported_samples = b[1];
  if (auto bad = check_count(r.reported_samples, r.protocol)) return *bad;
  r.sample_count = std::min(r.reported_samples, 3);
  r.timestamp = read_u16(b, 2);
  r.command_id = read_u16(b, 4);
  r.temperature_raw = read_i16(b, 6);
  read_samples(b, 8, r);
  r.magnetometer_raw = read_magnetometer(b, 56);
  return {r, {}};
}

ParsedReport parse_dk2_report(std::span<const uint8_t> b) {
  if (auto bad = check_frame(b, SensorProtocol::dk2, 64)) return *bad;
  SensorReport r;
  r.protocol = SensorProtocol::dk2;
  r.command_id = read_u16(b, 1);
  r.reported_samples = b[3];
  if (auto bad = check_count(r.reported_samples, r.protocol)) return *bad;
  r.sample_count = std::min(r.reported_samples, 2);
  r.total_samples = read_u16(b, 4);
  r.temperature_raw = read_i16(b, 6);
  r.timestamp = read_u32(b, 8);
  read_samples(b, 12, r);
  r.magnetometer_raw = read_magnetometer(b, 44);
  r.frame_count = read_u16(b, 50);
  r.frame_timestamp = read_u32(b, 52);
  r.frame_id = b[56];
  r.led_pattern_phase = b[57];
  r.exposure_count = read_u16(b, 58);
  r.exposure_timestamp = read_u32(b, 60);
  return {r, {}};
}

ParsedReport parse_sensor_report(SensorProtocol protocol, std::span<const uint8_t> bytes) {
  return protocol == SensorProtocol::dk1 ? parse_dk1_report(bytes) : parse_dk2_report(bytes);
}

uint8_t sensor_report_id(SensorProtocol protocol) { return protocol == SensorProtocol::dk1 ? 1 : 11; }
int sample_slots(SensorProtocol protocol) { return protocol == SensorProtocol::dk1 ? 3 : 2; }
int timestamp_bits(SensorProtocol protocol) { return protocol == SensorProtocol::dk1 ? 16 : 32; }
double timestamp_tick_s(SensorProtocol protocol) { return protocol == SensorProtocol::dk1 ? 1e-3 : 1e-6; }

int claimed_sample_count(std::span<const uint8_t> bytes) {
  const std::optional<SensorProtocol> p = bytes.empty() ? std::nullopt : protocol_of_report_id(bytes[0]);
  if (!p) return 0;
  const size_t at = *p == SensorProtocol::dk1 ? 1 : 3;
  return bytes.size() > at ? std::min<int>(bytes[at], sample_slots(*p)) : 0;
}

}  // namespace vrg::tracking
