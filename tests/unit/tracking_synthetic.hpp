// Synthetic head motion for the tracking tests (docs/tracking.md, measured errors): an orientation known in closed
// form, an IMU model with the noise, bias and 16-bit quantisation of an MPU-class sensor, and an encoder that packs
// the samples into Rift reports byte by byte, written independently of the engine's parsers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "tracking/recording.hpp"
#include "tracking/rift_models.hpp"

namespace vrg::test {

// One piece of motion in the head frame: a constant body rate (zero for a still period), or a nod, pitch
// A·sin(2π f τ) about the head's x axis over whole cycles.
struct MotionSegment {
  double duration_s = 0;
  glm::dvec3 rate_rad_s{0};
  double nod_amplitude_rad = 0;
  double nod_frequency_hz = 0;

  static MotionSegment still(double s) { return {s}; }
  static MotionSegment turn(double s, glm::dvec3 rate_deg_s);
  static MotionSegment nod(double s, double amplitude_deg, double frequency_hz);
};

class Motion {
 public:
  Motion(glm::dquat start, std::vector<MotionSegment> segments);

  glm::dquat orientation(double t_s) const;         // closed form
  glm::dvec3 rate_rad_s(double t_s) const;          // head frame
  glm::dvec3 angular_accel_rad_s2(double t_s) const;
  // The constant rate that turns orientation(t0) into orientation(t1): what an ideal integrating gyroscope reports.
  glm::dvec3 mean_rate_rad_s(double t0_s, double t1_s) const;
  double duration_s() const { return end_s_; }

 private:
  size_t segment_at(double t_s) const;
  glm::dquat partial(size_t i, double tau_s) const;

  std::vector<MotionSegment> segments_;
  std::vector<double> starts_s_;
  std::vector<glm::dquat> start_orientations_;
  double end_s_ = 0;
};

// The motion the fusion tests use: a still start, constant rates about each axis, a nod and a turn about a tilted
// axis, with still periods between, repeated to fill duration_s.
Motion test_motion(double duration_s);

struct ImuModel {
  double gyro_noise_rad_s = 0;  // per-sample standard deviation
  glm::dvec3 gyro_bias_rad_s{0};
  glm::dvec3 gyro_bias_drift_rad_s2{0};  // temperature drift, linear in time
  double gyro_lsb_rad_s = 0;  // 0: no 16-bit quantisation
  double accel_noise_m_s2 = 0;
  double accel_lsb_m_s2 = 0;
  glm::dvec3 lever_arm_m{0};  // the sensor from the centre of rotation, head frame
  glm::dvec3 magnetic_field_gauss{0, -0.42, -0.19};  // world frame: north along -Z, dipping 66°
  double magnetometer_noise_gauss = 0;
  uint32_t seed = 1;

  static ImuModel noise_free() { return {}; }
  // An InvenSense MPU-9250 at ±2000 °/s and ±16 g (docs/tracking.md states the figures).
  static ImuModel mpu_class();
};

inline constexpr double kStandardGravity_m_s2 = 9.80665;

struct SyntheticSample {
  double t_s = 0;  // on the motion's clock
  glm::dvec3 accel_m_s2{0}, gyro_rad_s{0}, magnetometer_gauss{0};
};

// Samples at 1 kHz from t = 0 to the motion's end.
std::vector<SyntheticSample> synthesize(const Motion& motion, const ImuModel& imu);

// Report encoders: samples (1 to the report's slots) into the bytes a Rift sends.
std::vector<uint8_t> encode_dk1_report(const SyntheticSample* samples, int count, uint16_t timestamp_ms,
                                       int reported_count = -1);
std::vector<uint8_t> encode_dk2_report(const SyntheticSample* samples, int count, uint32_t timestamp_us,
                                       uint16_t total_samples, int reported_count = -1);
// The 8 bytes of three 21-bit values (clamped to their range).
void pack21(int32_t x, int32_t y, int32_t z, uint8_t* out);

struct RecordingPlan {
  tracking::SensorProtocol protocol = tracking::SensorProtocol::dk2;
  int samples_per_report = 2;
  uint32_t first_timestamp = 0;  // device ticks of the first report's last sample: ms (DK1) or µs (DK2)
  double host_start_s = 1000.0;
  double latency_s = 0.0015, jitter_s = 0.0005;  // from the last sample to the host's read
  uint32_t seed = 7;
};

// Reports of consecutive samples, with host times after their last sample.
tracking::Recording make_recording(const std::vector<SyntheticSample>& samples, const RecordingPlan& plan);

// The device time the decoder gives sample t_s of a recording made with plan.
double device_time_s(const RecordingPlan& plan, double t_s);

// The recordings in configs/tracking: made from these motions by vrg_tracking_tests "[.generate-recordings]".
struct ShippedRecording {
  std::string file;  // under configs/tracking
  Motion motion;
  ImuModel imu;
  RecordingPlan plan;
  std::vector<std::string> comments;
};
std::vector<ShippedRecording> shipped_recordings();
// The recording itself, with its comments.
tracking::Recording make_shipped_recording(const ShippedRecording& r);

struct OrientationError {
  double total_deg = 0;
  double tilt_deg = 0;  // between the true and estimated "up" seen from the head
  double yaw_deg = 0;   // signed, about world +Y
};
OrientationError orientation_error(const glm::dquat& estimate, const glm::dquat& truth);

}  // namespace vrg::test
