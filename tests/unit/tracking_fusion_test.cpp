// 3-DoF fusion and prediction against motion whose orientation is known in closed form (docs/tracking.md, measured
// errors): reports encoded from the synthetic IMU go through the parser, the decoder and the filter.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tracking/fusion.hpp"
#include "tracking/orientation.hpp"
#include "tracking/prediction.hpp"
#include "tracking/sensor_decoder.hpp"
#include "tracking_synthetic.hpp"

using namespace vrg::tracking;
using vrg::test::ImuModel;
using vrg::test::Motion;
using vrg::test::MotionSegment;
using vrg::test::RecordingPlan;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct FusionRun {
  double max_total_deg = 0, final_total_deg = 0;
  double max_tilt_deg = 0, final_tilt_deg = 0;
  double max_abs_yaw_deg = 0, final_yaw_deg = 0;
  glm::dvec3 bias_error_deg_s{0};  // estimate minus truth at the end
  uint64_t samples = 0;
};

// Each sample is compared with the truth at its own time; the maxima skip the first settle_s seconds.
template <typename OnSample>
FusionRun run_fusion(const Motion& motion, const ImuModel& imu, const FusionParams& params, const RecordingPlan& plan,
                     double settle_s, OnSample on_sample) {
  const std::vector<vrg::test::SyntheticSample> samples = vrg::test::synthesize(motion, imu);
  const Recording rec = vrg::test::make_recording(samples, plan);
  SensorDecoder decoder(plan.protocol);
  OrientationFilter filter(params);
  FusionRun out;
  const double t0 = vrg::test::device_time_s(plan, 0);
  for (const RecordedReport& r : rec.reports) {
    const DecodedReport d = decoder.decode(r.bytes);
    REQUIRE(d.ok());
    for (int i = 0; i < d.sample_count; ++i) {
      filter.update(d.samples[size_t(i)]);
      const double t = d.samples[size_t(i)].device_time_s - t0;
      on_sample(t, filter);
      const vrg::test::OrientationError e = vrg::test::orientation_error(filter.orientation(), motion.orientation(t));
      out.final_total_deg = e.total_deg;
      out.final_tilt_deg = e.tilt_deg;
      out.final_yaw_deg = e.yaw_deg;
      if (t >= settle_s) {
        out.max_total_deg = std::max(out.max_total_deg, e.total_deg);
        out.max_tilt_deg = std::max(out.max_tilt_deg, e.tilt_deg);
        out.max_abs_yaw_deg = std::max(out.max_abs_yaw_deg, std::abs(e.yaw_deg));
      }
      ++out.samples;
    }
  }
  const double end = motion.duration_s();
  out.bias_error_deg_s = (filter.gyro_bias_rad_s() - (imu.gyro_bias_rad_s + imu.gyro_bias_drift_rad_s2 * end)) / kDeg;
  return out;
}

FusionRun run_fusion(const Motion& motion, const ImuModel& imu, const FusionParams& params, const RecordingPlan& plan,
                     double settle_s) {
  return run_fusion(motion, imu, params, plan, settle_s, [](double, const OrientationFilter&) {});
}

RecordingPlan dk2_plan() { return RecordingPlan{SensorProtocol::dk2, 2, 0xffff0000u}; }  // wraps after 65 ms
RecordingPlan dk1_plan() { return RecordingPlan{SensorProtocol::dk1, 3, 65000}; }        // wraps after 0.5 s

struct PredictionError {
  double max_deg = 0, rms_deg = 0;
};

// Orientations predicted horizon_s ahead from every 50th sample in [from_s, to_s - horizon_s], each checked when
// its time comes. absolute: against the truth there, which includes the fusion's own error at the sample; otherwise the
// predicted rotation from the sample's estimate against the true rotation over the same interval (the prediction
// alone).
PredictionError prediction_error(const Motion& motion, const ImuModel& imu, double horizon_s, bool absolute,
                                 double from_s = 1.5, double to_s = 1e9) {
  struct Pending {
    double due_s;
    glm::dquat from_estimate, predicted, from_truth;
  };
  std::vector<Pending> pending;
  PredictionError out;
  double sum_sq = 0;
  size_t checked = 0, sample = 0;
  run_fusion(motion, imu, FusionParams{}, dk2_plan(), 0, [&](double t, const OrientationFilter& f) {
    if (++sample % 50 == 0 && t >= from_s && t + horizon_s <= std::min(to_s, motion.duration_s())) {
      TrackedPose p{f.orientation(), f.angular_velocity_rad_s(), t, t, 0};
      pending.push_back({t + horizon_s, f.orientation(), predict_pose(p, t + horizon_s, kDefaultPredictionHorizon_s).orientation,
                         motion.orientation(t)});
    }
    for (auto it = pending.begin(); it != pending.end();) {
      if (it->due_s > t + 5e-4) {
        ++it;
        continue;
      }
      const glm::dquat truth = motion.orientation(it->due_s);
      const double e = absolute ? vrg::test::orientation_error(it->predicted, truth).total_deg
                                : vrg::test::orientation_error(glm::conjugate(it->from_estimate) * it->predicted,
                                                               glm::conjugate(it->from_truth) * truth)
                                      .total_deg;
      out.max_deg = std::max(out.max_deg, e);
      sum_sq += e * e;
      ++checked;
      it = pending.erase(it);
    }
  });
  REQUIRE(checked > 10);
  out.rms_deg = std::sqrt(sum_sq / double(checked));
  return out;
}

Motion nod_motion() {
  return Motion(glm::dquat(1, 0, 0, 0), {MotionSegment::still(2.0), MotionSegment::nod(5.0, 20, 1.0)});
}

Motion constant_rate_motion() {
  return Motion(glm::dquat(1, 0, 0, 0),
                {MotionSegment::still(1.0), MotionSegment::turn(3.0, glm::dvec3(30, 120, -20))});
}

}  // namespace

TEST_CASE("yaw, pitch and roll follow the frame conventions") {
  const YawPitchRoll a{0.7, -0.3, 0.2};
  const YawPitchRoll b = yaw_pitch_roll(from_yaw_pitch_roll(a));
  CHECK(b.yaw_rad == Approx(0.7));
  CHECK(b.pitch_rad == Approx(-0.3));
  CHECK(b.roll_rad == Approx(0.2));
  // A positive yaw turns the head left: forward (-Z) goes to -X. A positive pitch looks up.
  const glm::dvec3 left = from_yaw_pitch_roll({std::numbers::pi / 2, 0, 0}) * glm::dvec3(0, 0, -1);
  CHECK(left.x == Approx(-1));
  const glm::dvec3 up = from_yaw_pitch_roll({0, std::numbers::pi / 2, 0}) * glm::dvec3(0, 0, -1);
  CHECK(up.y == Approx(1));
  // The exact step of a constant rate: 90°/s about +Y for 1 s is a quarter turn to the left.
  const glm::dquat step = rotation_step(glm::dvec3(0, std::numbers::pi / 2, 0), 1.0);
  CHECK(yaw_pitch_roll(step).yaw_rad == Approx(std::numbers::pi / 2));
  CHECK(rotation_step(glm::dvec3(0), 0.01).w == 1.0);
}

TEST_CASE("the first sample sets the tilt from gravity with yaw 0") {
  const glm::dquat truth = from_yaw_pitch_roll({0, 12 * kDeg, -7 * kDeg});
  const glm::dvec3 accel = glm::conjugate(truth) * glm::dvec3(0, 9.81, 0);
  const YawPitchRoll got = yaw_pitch_roll(level_orientation(accel));
  CHECK(got.yaw_rad == Approx(0).margin(1e-12));
  CHECK(got.pitch_rad == Approx(12 * kDeg));
  CHECK(got.roll_rad == Approx(-7 * kDeg));
}

TEST_CASE("a positive rate about the head's +Y turns the fused yaw left") {
  OrientationFilter f;
  for (int k = 0; k <= 500; ++k) {
    ImuSample s;
    s.device_time_s = k * 1e-3;
    s.accel_m_s2 = {0, 9.81, 0};
    s.gyro_rad_s = {0, k == 0 ? 0.0 : 1.0, 0};
    f.update(s);
  }
  CHECK(yaw_pitch_roll(f.orientation()).yaw_rad == Approx(0.5).epsilon(1e-9));
  CHECK(f.angular_velocity_rad_s().y == Approx(1.0).epsilon(1e-6));
}

TEST_CASE("noise-free motion fused for 60 s stays within 0.5 degrees of the truth") {
  const Motion motion = vrg::test::test_motion(60.0);
  REQUIRE(motion.duration_s() >= 60.0);
  SECTION("DK2/CV1 reports, u32 stamps wrapping") {
    const FusionRun r = run_fusion(motion, ImuModel::noise_free(), FusionParams{}, dk2_plan(), 0);
    CAPTURE(r.max_total_deg, r.final_total_deg);
    CHECK(r.samples == 60001 + uint64_t(std::llround((motion.duration_s() - 60) * 1000)));
    CHECK(r.final_total_deg < 0.5);
    CHECK(r.max_total_deg < 0.5);
  }
  SECTION("DK1 reports of 3 samples, u16 stamps wrapping") {
    const FusionRun r = run_fusion(motion, ImuModel::noise_free(), FusionParams{}, dk1_plan(), 0);
    CAPTURE(r.max_total_deg, r.final_total_deg);
    CHECK(r.max_total_deg < 0.5);
  }
}

TEST_CASE("with MPU-class noise, bias and quantisation the tilt stays under 1 degree and yaw drift is bounded") {
  const Motion motion = vrg::test::test_motion(60.0);
  // The first 3 s are the still start, during which the bias is calibrated and the tilt snapped.
  const FusionRun r = run_fusion(motion, ImuModel::mpu_class(), FusionParams{}, dk2_plan(), 3.0);
  CAPTURE(r.max_tilt_deg, r.final_tilt_deg, r.final_yaw_deg, r.max_abs_yaw_deg, r.bias_error_deg_s.x,
          r.bias_error_deg_s.y, r.bias_error_deg_s.z);
  CHECK(r.max_tilt_deg < 1.0);
  // Yaw has no absolute reference: it drifts with the residual bias. Reported in docs/tracking.md; bounded here so
  // a worse filter fails.
  CHECK(r.max_abs_yaw_deg < 2.0);
  CHECK(glm::length(r.bias_error_deg_s) < 0.05);
}

TEST_CASE("without bias estimation the same gyroscope drifts by tens of degrees") {
  FusionParams p;
  p.bias_calibration_samples = 0;
  p.bias_time_constant_s = 1e12;
  const FusionRun r = run_fusion(vrg::test::test_motion(30.0), ImuModel::mpu_class(), p, dk2_plan(), 3.0);
  CAPTURE(r.max_abs_yaw_deg);
  CHECK(r.max_abs_yaw_deg > 30.0);
}

TEST_CASE("an orientation predicted 20 ms ahead on a constant-rate rotation is within 0.1 degrees") {
  const double worst = prediction_error(constant_rate_motion(), ImuModel::noise_free(), 0.020, true).max_deg;
  CAPTURE(worst);
  CHECK(worst < 0.1);
  // Not predicting at all would be off by the 20 ms of rotation at 127°/s.
  CHECK(glm::length(glm::dvec3(30, 120, -20)) * 0.020 > 2.5);
}

TEST_CASE("prediction stops at its horizon and never goes back before the sample") {
  TrackedPose p;
  p.angular_velocity_rad_s = {0, 1.0, 0};
  p.sample_time_s = 10.0;
  const TrackedPose far = predict_pose(p, 10.2, 0.05);
  CHECK(far.predicted_for_s == Approx(10.05));
  CHECK(yaw_pitch_roll(far.orientation).yaw_rad == Approx(0.05));
  const TrackedPose past = predict_pose(p, 9.0, 0.05);
  CHECK(past.predicted_for_s == 10.0);
  CHECK(past.orientation.w == 1.0);
}

TEST_CASE("the magnetometer, when enabled, holds yaw against a drifting gyroscope bias") {
  ImuModel imu = ImuModel::mpu_class();
  imu.gyro_bias_drift_rad_s2 = {0, 0.02 * kDeg, 0};  // a fast temperature drift about the vertical
  const Motion motion = vrg::test::test_motion(60.0);
  FusionParams with_mag;
  with_mag.magnetometer = true;
  const FusionRun off = run_fusion(motion, imu, FusionParams{}, dk2_plan(), 3.0);
  const FusionRun on = run_fusion(motion, imu, with_mag, dk2_plan(), 3.0);
  CAPTURE(off.final_yaw_deg, on.final_yaw_deg, on.max_abs_yaw_deg);
  CHECK(std::abs(on.final_yaw_deg) < 0.5 * std::abs(off.final_yaw_deg));
}

TEST_CASE("a slow turn faster than the bias gate is not learnt as bias") {
  // 2°/s for 10 s after a still start: "still" for the tilt test (under 0.1 rad/s), not for bias learning.
  const Motion motion(glm::dquat(1, 0, 0, 0), {MotionSegment::still(3.0), MotionSegment::turn(10.0, {0, 2, 0}),
                                               MotionSegment::still(1.0)});
  const FusionRun r = run_fusion(motion, ImuModel::mpu_class(), FusionParams{}, dk2_plan(), 3.0);
  CAPTURE(r.final_yaw_deg, r.max_abs_yaw_deg);
  CHECK(std::abs(r.final_yaw_deg) < 0.5);  // of the 20° turned
}

TEST_CASE("a gap in the samples integrates no longer than max_step_s") {
  OrientationFilter f;
  ImuSample s;
  s.accel_m_s2 = {0, 9.81, 0};
  s.gyro_rad_s = {0, 1.0, 0};
  f.update(s);
  s.device_time_s = 5.0;  // 5 s later
  f.update(s);
  CHECK(yaw_pitch_roll(f.orientation()).yaw_rad == Approx(0.1));
  f.restart_time();
  s.device_time_s = 0.5;  // a new device clock: no time passes
  f.update(s);
  CHECK(yaw_pitch_roll(f.orientation()).yaw_rad == Approx(0.1));
}

TEST_CASE("a headset turned exactly upside down is corrected to it, without NaN") {
  // Gravity measured along the head's -Y, exactly opposite the world's up: the tilt error is 180° about no unique
  // axis. The head's measured up (-Y) must end up pointing at the world's up.
  OrientationFilter f;
  ImuSample s;
  s.accel_m_s2 = {0, 9.81, 0};
  f.update(s);
  s.accel_m_s2 = {0, -9.81, 0};
  for (int k = 1; k <= 60000; ++k) {
    s.device_time_s = k * 1e-3;
    f.update(s);
    REQUIRE(std::isfinite(f.orientation().w));
  }
  const glm::dvec3 up = f.orientation() * glm::dvec3(0, -1, 0);
  CHECK(std::acos(std::clamp(up.y, -1.0, 1.0)) < 1 * kDeg);
}

// Prints the figures docs/tracking.md quotes: vrg_tracking_tests "[.figures]"
TEST_CASE("tracking figures", "[.figures]") {
  const Motion motion = vrg::test::test_motion(60.0);
  const FusionRun clean = run_fusion(motion, ImuModel::noise_free(), FusionParams{}, dk2_plan(), 0);
  const FusionRun clean_dk1 = run_fusion(motion, ImuModel::noise_free(), FusionParams{}, dk1_plan(), 0);
  const FusionRun noisy = run_fusion(motion, ImuModel::mpu_class(), FusionParams{}, dk2_plan(), 3.0);
  std::printf("motion: %.1f s\n", motion.duration_s());
  std::printf("noise-free DK2: max %.4f deg, final %.4f deg\n", clean.max_total_deg, clean.final_total_deg);
  std::printf("noise-free DK1: max %.4f deg, final %.4f deg\n", clean_dk1.max_total_deg, clean_dk1.final_total_deg);
  std::printf("MPU-class: max tilt %.3f deg (final %.3f), yaw final %.3f deg, max |yaw| %.3f deg, max total %.3f\n",
              noisy.max_tilt_deg, noisy.final_tilt_deg, noisy.final_yaw_deg, noisy.max_abs_yaw_deg, noisy.max_total_deg);
  std::printf("  bias error at the end: %.4f %.4f %.4f deg/s\n", noisy.bias_error_deg_s.x, noisy.bias_error_deg_s.y,
              noisy.bias_error_deg_s.z);
  for (int seed : {2, 3, 4, 5}) {
    ImuModel imu = ImuModel::mpu_class();
    imu.seed = uint32_t(seed);
    const FusionRun r = run_fusion(motion, imu, FusionParams{}, dk2_plan(), 3.0);
    std::printf("  seed %d: max tilt %.3f deg, yaw final %.3f deg, max |yaw| %.3f deg\n", seed, r.max_tilt_deg,
                r.final_yaw_deg, r.max_abs_yaw_deg);
  }
  for (double tau : {1.0, 2.0, 5.0, 10.0}) {
    FusionParams p;
    p.bias_time_constant_s = tau;
    const FusionRun r = run_fusion(motion, ImuModel::mpu_class(), p, dk2_plan(), 3.0);
    std::printf("  bias time constant %4.1f s: yaw final %.3f deg, max tilt %.3f deg, final tilt %.3f deg\n", tau,
                r.final_yaw_deg, r.max_tilt_deg, r.final_tilt_deg);
  }
  {
    const Motion slow(glm::dquat(1, 0, 0, 0), {MotionSegment::still(3.0), MotionSegment::turn(10.0, {0, 2, 0}),
                                               MotionSegment::still(1.0)});
    const FusionRun r = run_fusion(slow, ImuModel::mpu_class(), FusionParams{}, dk2_plan(), 3.0);
    FusionParams no_gate;
    no_gate.bias_still_gyro_rad_s = 1e9;
    const FusionRun g = run_fusion(slow, ImuModel::mpu_class(), no_gate, dk2_plan(), 3.0);
    std::printf("2 deg/s turn for 10 s: yaw error at the end %.3f deg (%.3f deg without the bias gate)\n",
                r.final_yaw_deg, g.final_yaw_deg);
  }
  for (double deadband : {0.0, 0.005, 0.01, 0.02}) {
    FusionParams p;
    p.tilt_deadband_rad = deadband;
    double worst = 0, sum = 0;
    for (uint32_t seed = 1; seed <= 5; ++seed) {
      ImuModel imu = ImuModel::mpu_class();
      imu.seed = seed;
      const FusionRun r = run_fusion(motion, imu, p, dk2_plan(), 3.0);
      worst = std::max(worst, r.max_tilt_deg);
      sum += r.max_tilt_deg;
    }
    std::printf("  tilt deadband %.3f rad: max tilt over seeds 1-5: worst %.3f deg, mean %.3f deg\n", deadband, worst,
                sum / 5);
  }
  for (double h : {0.010, 0.020, 0.050}) {
    const PredictionError constant = prediction_error(constant_rate_motion(), ImuModel::noise_free(), h, true);
    const PredictionError constant_noisy = prediction_error(constant_rate_motion(), ImuModel::mpu_class(), h, false);
    // Inside the nod: its start and end are steps in the rate that no prediction can see coming.
    const PredictionError nod = prediction_error(nod_motion(), ImuModel::noise_free(), h, false, 2.1, 7.0);
    const PredictionError nod_noisy = prediction_error(nod_motion(), ImuModel::mpu_class(), h, false, 2.1, 7.0);
    std::printf("prediction %2.0f ms: constant rate, noise-free, vs truth max %.4f deg; MPU-class max %.4f rms %.4f; "
                "nod noise-free max %.4f rms %.4f; MPU-class max %.4f rms %.4f\n",
                h * 1e3, constant.max_deg, constant_noisy.max_deg, constant_noisy.rms_deg, nod.max_deg, nod.rms_deg,
                nod_noisy.max_deg, nod_noisy.rms_deg);
  }
  ImuModel drift = ImuModel::mpu_class();
  drift.gyro_bias_drift_rad_s2 = {0, 0.02 * kDeg, 0};
  FusionParams with_mag;
  with_mag.magnetometer = true;
  const FusionRun off = run_fusion(motion, drift, FusionParams{}, dk2_plan(), 3.0);
  const FusionRun on = run_fusion(motion, drift, with_mag, dk2_plan(), 3.0);
  std::printf("yaw bias drifting 0.02 deg/s^2: final yaw %.3f deg without the magnetometer, %.3f with\n",
              off.final_yaw_deg, on.final_yaw_deg);
}
