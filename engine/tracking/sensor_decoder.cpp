#include "tracking/sensor_decoder.hpp"

#include <cmath>
#include <numeric>

#include "core/text.hpp"

namespace vrg::tracking {

uint64_t DecoderStats::rejected_total() const { return std::accumulate(rejected.begin(), rejected.end(), uint64_t(0)); }

SensorDecoder::SensorDecoder(std::optional<SensorProtocol> protocol, DecoderLimits limits)
    : protocol_(protocol), limits_(limits) {
  if (protocol_) unwrap_ = TimestampUnwrapper(timestamp_bits(*protocol_));
}

DecodedReport SensorDecoder::reject(Rejection r) {
  ++stats_.rejected[size_t(r.reason)];
  DecodedReport out;
  out.rejection = std::move(r);
  return out;
}

std::optional<Rejection> SensorDecoder::check_time(const SensorReport& r) const {
  const std::optional<int64_t> d = unwrap_.difference(r.timestamp);
  if (!d) return std::nullopt;
  const double tick_s = timestamp_tick_s(r.protocol);
  const double step_ms = double(*d) * tick_s * 1e3;
  if (*d == 0) return Rejection{RejectReason::timestamp_backwards, "the timestamp repeats the previous report's"};
  if (*d < 0)
    return Rejection{RejectReason::timestamp_backwards, "the timestamp goes back " + fixed(-step_ms, 3) + " ms"};
  if (double(*d) * tick_s > limits_.max_forward_jump_s)
    return Rejection{RejectReason::timestamp_jump, "the timestamp jumps " + fixed(step_ms, 3) + " ms ahead (more than " +
                                                       fixed(limits_.max_forward_jump_s * 1e3, 0) + " ms)"};
  return std::nullopt;
}

DecodedReport SensorDecoder::decode(std::span<const uint8_t> bytes) {
  ++stats_.reports;
  if (!protocol_) {
    // A device named by ids the table lacks: its first sensor report says which protocol it speaks.
    const std::optional<SensorProtocol> p = bytes.empty() ? std::nullopt : protocol_of_report_id(bytes[0]);
    if (!p) {
      if (bytes.empty()) return reject({RejectReason::wrong_length, "empty report"});
      return reject({RejectReason::wrong_report_id, "report id " + std::to_string(bytes[0]) +
                                                        " is not a sensor report (1: DK1, 11: DK2/CV1)"});
    }
    protocol_ = p;
    unwrap_ = TimestampUnwrapper(timestamp_bits(*p));
  }
  ParsedReport parsed = parse_sensor_report(*protocol_, bytes);
  if (!parsed.ok()) return reject(std::move(parsed.rejection));
  const SensorReport& r = *parsed.report;

  DecodedReport out;
  if (std::optional<Rejection> bad = check_time(r)) {
    if (++time_rejections_in_a_row_ < limits_.resync_after) return reject(std::move(*bad));
    unwrap_.reset();
    out.resynced = true;
    ++stats_.resyncs;
  }
  time_rejections_in_a_row_ = 0;
  const double last_s = double(unwrap_.accept(r.timestamp)) * timestamp_tick_s(r.protocol);
  out.sample_count = r.sample_count;
  out.lost_samples = r.reported_samples - r.sample_count;
  for (int i = 0; i < r.sample_count; ++i) {
    ImuSample& s = out.samples[size_t(i)];
    s.device_time_s = last_s - double(r.sample_count - 1 - i) * kImuSamplePeriod_s;
    s.accel_m_s2 = r.accel_m_s2(i);
    s.gyro_rad_s = r.gyro_rad_s(i);
    s.magnetometer_gauss = r.magnetometer_gauss();
    s.temperature_c = r.temperature_c();
  }
  stats_.samples += uint64_t(r.sample_count);
  stats_.lost_samples += uint64_t(out.lost_samples);
  return out;
}

}  // namespace vrg::tracking
