#include "tracking_synthetic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace vrg::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPeriod_s = 1e-3;

double quantise(double v, double lsb) { return lsb > 0 ? std::round(v / lsb) * lsb : v; }

glm::dvec3 quantise(const glm::dvec3& v, double lsb) { return {quantise(v.x, lsb), quantise(v.y, lsb), quantise(v.z, lsb)}; }

int32_t packed_units(double v) { return int32_t(std::clamp<long long>(std::llround(v / 1e-4), -(1 << 20), (1 << 20) - 1)); }

int16_t gauss_units(double v) { return int16_t(std::clamp<long long>(std::llround(v / 1e-4), -32768, 32767)); }

void put16(std::vector<uint8_t>& b, size_t at, uint16_t v) {
  b[at] = uint8_t(v & 0xff);
  b[at + 1] = uint8_t(v >> 8);
}

void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  put16(b, at, uint16_t(v & 0xffff));
  put16(b, at + 2, uint16_t(v >> 16));
}

void put_sample(std::vector<uint8_t>& b, size_t at, const SyntheticSample& s) {
  pack21(packed_units(s.accel_m_s2.x), packed_units(s.accel_m_s2.y), packed_units(s.accel_m_s2.z), &b[at]);
  pack21(packed_units(s.gyro_rad_s.x), packed_units(s.gyro_rad_s.y), packed_units(s.gyro_rad_s.z), &b[at + 8]);
}

void put_magnetometer(std::vector<uint8_t>& b, size_t at, const glm::dvec3& m) {
  put16(b, at, uint16_t(gauss_units(m.x)));
  put16(b, at + 2, uint16_t(gauss_units(m.y)));
  put16(b, at + 4, uint16_t(gauss_units(m.z)));
}

}  // namespace

MotionSegment MotionSegment::turn(double s, glm::dvec3 rate_deg_s) { return {s, rate_deg_s * kDeg}; }

MotionSegment MotionSegment::nod(double s, double amplitude_deg, double frequency_hz) {
  return {s, glm::dvec3(0), amplitude_deg * kDeg, frequency_hz};
}

Motion::Motion(glm::dquat start, std::vector<MotionSegment> segments) : segments_(std::move(segments)) {
  glm::dquat q = start;
  for (size_t i = 0; i < segments_.size(); ++i) {
    starts_s_.push_back(end_s_);
    start_orientations_.push_back(q);
    q = q * partial(i, segments_[i].duration_s);
    end_s_ += segments_[i].duration_s;
  }
  starts_s_.push_back(end_s_);
  start_orientations_.push_back(q);
}

size_t Motion::segment_at(double t_s) const {
  const auto it = std::upper_bound(starts_s_.begin(), starts_s_.end() - 1, t_s);
  return size_t(std::max<std::ptrdiff_t>(0, it - starts_s_.begin() - 1));
}

glm::dquat Motion::partial(size_t i, double tau_s) const {
  const MotionSegment& m = segments_[i];
  if (m.nod_frequency_hz > 0)
    return glm::angleAxis(m.nod_amplitude_rad * std::sin(2 * std::numbers::pi * m.nod_frequency_hz * tau_s),
                          glm::dvec3(1, 0, 0));
  const double rate = glm::length(m.rate_rad_s);
  if (rate == 0) return glm::dquat(1, 0, 0, 0);
  return glm::angleAxis(rate * tau_s, m.rate_rad_s / rate);
}

glm::dquat Motion::orientation(double t_s) const {
  t_s = std::clamp(t_s, 0.0, end_s_);
  const size_t i = segment_at(t_s);
  if (i >= segments_.size()) return start_orientations_.back();
  return start_orientations_[i] * partial(i, t_s - starts_s_[i]);
}

glm::dvec3 Motion::rate_rad_s(double t_s) const {
  const size_t i = std::min(segment_at(t_s), segments_.size() - 1);
  const MotionSegment& m = segments_[i];
  if (m.nod_frequency_hz == 0) return m.rate_rad_s;
  const double w = 2 * std::numbers::pi * m.nod_frequency_hz;
  return {m.nod_amplitude_rad * w * std::cos(w * (t_s - starts_s_[i])), 0, 0};
}

glm::dvec3 Motion::angular_accel_rad_s2(double t_s) const {
  const size_t i = std::min(segment_at(t_s), segments_.size() - 1);
  const MotionSegment& m = segments_[i];
  if (m.nod_frequency_hz == 0) return glm::dvec3(0);
  const double w = 2 * std::numbers::pi * m.nod_frequency_hz;
  return {-m.nod_amplitude_rad * w * w * std::sin(w * (t_s - starts_s_[i])), 0, 0};
}

glm::dvec3 Motion::mean_rate_rad_s(double t0_s, double t1_s) const {
  glm::dquat d = glm::conjugate(orientation(t0_s)) * orientation(t1_s);
  if (d.w < 0) d = -d;
  const glm::dvec3 v(d.x, d.y, d.z);
  const double s = glm::length(v);
  if (s == 0) return glm::dvec3(0);
  return v / s * (2 * std::atan2(s, d.w) / (t1_s - t0_s));
}

Motion test_motion(double duration_s) {
  using S = MotionSegment;
  const std::vector<S> cycle = {
      S::turn(3.0, {0, 60, 0}),    S::still(2.0),  S::turn(1.0, {30, 0, 0}),  S::turn(1.0, {-30, 0, 0}),
      S::turn(1.0, {0, 0, -40}),   S::turn(1.0, {0, 0, 40}), S::still(1.5), S::nod(3.0, 20, 1.0),
      S::turn(2.0, {25, 25, 25}),  S::still(2.0),  S::turn(2.0, {0, -45, 0}), S::still(2.0),
  };
  std::vector<S> segments = {S::still(3.0)};
  double t = 3.0;
  while (t < duration_s) {
    for (S s : cycle) {
      if (t >= duration_s) break;
      if (s.nod_frequency_hz == 0) s.duration_s = std::min(s.duration_s, duration_s - t);
      segments.push_back(s);
      t += s.duration_s;
    }
  }
  glm::dquat start = glm::angleAxis(10 * kDeg, glm::dvec3(1, 0, 0)) * glm::angleAxis(-5 * kDeg, glm::dvec3(0, 0, 1));
  return Motion(start, segments);
}

ImuModel ImuModel::mpu_class() {
  ImuModel m;
  m.gyro_noise_rad_s = 0.005 * std::sqrt(500.0) * kDeg;  // 0.005 °/s/√Hz over the 500 Hz band of 1 kHz samples
  m.gyro_bias_rad_s = glm::dvec3(1.5, -2.5, 1.0) * kDeg;
  m.gyro_bias_drift_rad_s2 = glm::dvec3(0.002, -0.003, 0.001) * kDeg;
  m.gyro_lsb_rad_s = 4000.0 / 65536.0 * kDeg;  // ±2000 °/s in 16 bits
  m.accel_noise_m_s2 = 300e-6 * kStandardGravity_m_s2 * std::sqrt(500.0);  // 300 µg/√Hz
  m.accel_lsb_m_s2 = 32.0 / 65536.0 * kStandardGravity_m_s2;  // ±16 g in 16 bits
  m.lever_arm_m = {0, 0.10, -0.08};  // 10 cm above and 8 cm in front of the neck's pivot
  m.magnetometer_noise_gauss = 0.002;
  return m;
}

std::vector<SyntheticSample> synthesize(const Motion& motion, const ImuModel& imu) {
  std::mt19937 rng(imu.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto noise = [&](double sigma) { return glm::dvec3(normal(rng), normal(rng), normal(rng)) * sigma; };
  const size_t n = size_t(std::llround(motion.duration_s() / kPeriod_s)) + 1;
  std::vector<SyntheticSample> out(n);
  for (size_t k = 0; k < n; ++k) {
    const double t = double(k) * kPeriod_s;
    SyntheticSample& s = out[k];
    s.t_s = t;
    const glm::dquat q = motion.orientation(t);
    const glm::dvec3 w = motion.rate_rad_s(t);
    // The specific force at the sensor: gravity's reaction plus the lever arm's tangential and centripetal terms.
    const glm::dvec3 lever =
        glm::cross(motion.angular_accel_rad_s2(t), imu.lever_arm_m) + glm::cross(w, glm::cross(w, imu.lever_arm_m));
    const glm::dvec3 accel = glm::conjugate(q) * glm::dvec3(0, kStandardGravity_m_s2, 0) + lever;
    s.accel_m_s2 = quantise(accel + noise(imu.accel_noise_m_s2), imu.accel_lsb_m_s2);
    const glm::dvec3 rate = k == 0 ? w : motion.mean_rate_rad_s(t - kPeriod_s, t);
    const glm::dvec3 bias = imu.gyro_bias_rad_s + imu.gyro_bias_drift_rad_s2 * t;
    s.gyro_rad_s = quantise(rate + bias + noise(imu.gyro_noise_rad_s), imu.gyro_lsb_rad_s);
    s.magnetometer_gauss = glm::conjugate(q) * imu.magnetic_field_gauss + noise(imu.magnetometer_noise_gauss);
  }
  return out;
}

void pack21(int32_t x, int32_t y, int32_t z, uint8_t* out) {
  const auto field = [](int32_t v) { return uint64_t(uint32_t(std::clamp(v, -(1 << 20), (1 << 20) - 1)) & 0x1fffff); };
  const uint64_t word = (field(x) << 43) | (field(y) << 22) | (field(z) << 1);
  for (int i = 0; i < 8; ++i) out[i] = uint8_t(word >> (56 - 8 * i));
}

std::vector<uint8_t> encode_dk1_report(const SyntheticSample* samples, int count, uint16_t timestamp_ms,
                                       int reported_count) {
  std::vector<uint8_t> b(64, 0);
  b[0] = 1;
  b[1] = uint8_t(reported_count < 0 ? count : reported_count);
  put16(b, 2, timestamp_ms);
  put16(b, 6, 2500);  // 25.00 °C
  for (int i = 0; i < count; ++i) put_sample(b, 8 + 16 * size_t(i), samples[i]);
  put_magnetometer(b, 56, samples[count - 1].magnetometer_gauss);
  return b;
}

std::vector<uint8_t> encode_dk2_report(const SyntheticSample* samples, int count, uint32_t timestamp_us,
                                       uint16_t total_samples, int reported_count) {
  std::vector<uint8_t> b(64, 0);
  b[0] = 11;
  b[3] = uint8_t(reported_count < 0 ? count : reported_count);
  put16(b, 4, total_samples);
  put16(b, 6, 2500);
  put32(b, 8, timestamp_us);
  for (int i = 0; i < count; ++i) put_sample(b, 12 + 16 * size_t(i), samples[i]);
  put_magnetometer(b, 44, samples[count - 1].magnetometer_gauss);
  return b;
}

tracking::Recording make_recording(const std::vector<SyntheticSample>& samples, const RecordingPlan& plan) {
  tracking::Recording rec;
  const bool dk1 = plan.protocol == tracking::SensorProtocol::dk1;
  rec.vendor_id = tracking::kOculusVendorId;
  rec.product_id = dk1 ? 0x0001 : 0x0021;
  std::mt19937 rng(plan.seed);
  std::uniform_real_distribution<double> jitter(0.0, plan.jitter_s);
  int64_t last_host_us = 0;
  for (size_t first = 0; first < samples.size(); first += size_t(plan.samples_per_report)) {
    const int count = int(std::min(samples.size() - first, size_t(plan.samples_per_report)));
    const double t_last = samples[first + size_t(count) - 1].t_s;
    tracking::RecordedReport r;
    if (dk1) {
      r.bytes = encode_dk1_report(&samples[first], count, uint16_t(plan.first_timestamp + std::llround(t_last * 1e3)));
    } else {
      r.bytes = encode_dk2_report(&samples[first], count, uint32_t(plan.first_timestamp + std::llround(t_last * 1e6)),
                                  uint16_t(first));
    }
    r.host_time_us = std::max<int64_t>(last_host_us, std::llround((plan.host_start_s + t_last + plan.latency_s + jitter(rng)) * 1e6));
    last_host_us = r.host_time_us;
    rec.reports.push_back(std::move(r));
  }
  return rec;
}

std::vector<ShippedRecording> shipped_recordings() {
  using S = MotionSegment;
  const std::string made = "synthetic: not recorded from a headset; made by vrg_tracking_tests \"[.generate-recordings]\"";
  const std::string imu = "IMU: MPU-class noise, gyroscope bias (1.5, -2.5, 1.0) deg/s, 16-bit quantisation "
                          "(docs/tracking.md, measured errors)";
  ImuModel dk2_imu = ImuModel::mpu_class();
  dk2_imu.seed = 11;
  ImuModel dk1_imu = ImuModel::mpu_class();
  dk1_imu.seed = 12;
  RecordingPlan dk2_plan{tracking::SensorProtocol::dk2, 2, 0xfffe7960u, 5000.0, 0.0015, 0.0005, 11};  // wraps at 0.1 s
  RecordingPlan dk1_plan{tracking::SensorProtocol::dk1, 3, 65000, 7000.0, 0.0015, 0.0005, 12};        // wraps at 0.536 s
  return {
      {"rift_dk2_synthetic.txt",
       Motion(glm::dquat(1, 0, 0, 0), {S::still(1.0), S::turn(1.5, {0, 60, 0}), S::still(0.5), S::nod(1.0, 15, 1.0),
                                       S::turn(1.5, {0, -60, 0}), S::still(0.5)}),
       dk2_imu, dk2_plan,
       {made, "motion: still 1 s; yaw left at 60 deg/s for 1.5 s; still 0.5 s; a nod of +-15 deg at 1 Hz for 1 s; "
              "yaw right at 60 deg/s for 1.5 s; still 0.5 s",
        imu, "Rift DK2 reports: 2 samples every 2 ms, the u32 timestamp wrapping 0.1 s in"}},
      {"rift_dk1_synthetic.txt",
       Motion(glm::dquat(1, 0, 0, 0), {S::still(0.6), S::turn(1.0, {0, 45, 0}), S::still(0.4)}), dk1_imu, dk1_plan,
       {made, "motion: still 0.6 s; yaw left at 45 deg/s for 1 s; still 0.4 s", imu,
        "Rift DK1 reports: 3 samples every 3 ms, the u16 timestamp wrapping 0.536 s in"}},
  };
}

tracking::Recording make_shipped_recording(const ShippedRecording& r) {
  tracking::Recording rec = make_recording(synthesize(r.motion, r.imu), r.plan);
  rec.comments = r.comments;
  return rec;
}

double device_time_s(const RecordingPlan& plan, double t_s) {
  return plan.protocol == tracking::SensorProtocol::dk1 ? (plan.first_timestamp + t_s * 1e3) * 1e-3
                                                         : (plan.first_timestamp + t_s * 1e6) * 1e-6;
}

OrientationError orientation_error(const glm::dquat& estimate, const glm::dquat& truth) {
  const auto angle_of = [](glm::dquat q) {
    const double s = glm::length(glm::dvec3(q.x, q.y, q.z));
    return 2 * std::atan2(s, std::abs(q.w));
  };
  OrientationError e;
  e.total_deg = angle_of(glm::conjugate(estimate) * truth) / kDeg;
  const glm::dvec3 up_est = glm::conjugate(estimate) * glm::dvec3(0, 1, 0);
  const glm::dvec3 up_true = glm::conjugate(truth) * glm::dvec3(0, 1, 0);
  e.tilt_deg = std::atan2(glm::length(glm::cross(up_est, up_true)), glm::dot(up_est, up_true)) / kDeg;
  // The world-frame error's twist about +Y.
  const glm::dquat w = estimate * glm::conjugate(truth);
  e.yaw_deg = std::remainder(2 * std::atan2(w.y, w.w), 2 * std::numbers::pi) / kDeg;
  return e;
}

}  // namespace vrg::test
