// 3-DoF orientation fusion (docs/tracking.md, fusion): the gyroscope integrated with exact quaternion steps, tilt
// corrected from the accelerometer while the head is still, the gyroscope bias learnt while still, and an optional
// magnetometer yaw correction (off by default: docs/tracking.md says why).
#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "tracking/sensor_decoder.hpp"

namespace vrg::tracking {

// Defaults from OpenHMD's and Monado's 3-DoF filters (docs/tracking.md, fusion parameters).
struct FusionParams {
  // A sample is "level" when |a| is within gravity_tolerance of gravity and the bias-corrected rate is under
  // still_gyro; the head is still after more than still_samples level samples in a row.
  double gravity_m_s2 = 9.82;
  double gravity_tolerance_m_s2 = 0.8;
  double still_gyro_rad_s = 0.1;
  int still_samples = 50;
  // While still, the tilt error is measured from the mean of this many world-frame accelerations ...
  int accel_mean_samples = 20;
  // ... ignored below this angle ...
  double tilt_deadband_rad = 0.01;
  // ... removed at once during the first updates ...
  int snap_updates = 2000;
  // ... and afterwards at a rate limited between these two: the still rate at rest, rising with the rotation rate
  // to the moving rate at full_correction_gyro (a correction is least visible while the head turns).
  double still_correction_rad_s = std::numbers::pi / 60;  // 180° per 60 s
  double moving_correction_rad_s = std::numbers::pi / 5;  // 180° per 5 s
  double full_correction_gyro_rad_s = 1.0;
  // Gyroscope bias: the mean of the first bias_calibration_samples still samples; after that a running average with
  // this time constant over still samples whose corrected rate is also under bias_still_gyro, so that a slow head
  // turn is not learnt as bias unless it is slower than that.
  int bias_calibration_samples = 2000;
  double bias_time_constant_s = 2.0;
  double bias_still_gyro_rad_s = 0.02;
  // The angular velocity reported and used for prediction: the bias-corrected rate low-passed with this constant.
  double angular_velocity_time_constant_s = 0.005;
  // A longer gap between samples (lost reports) is integrated as this long.
  double max_step_s = 0.1;
  bool magnetometer = false;
  double magnetometer_correction_rad_s = std::numbers::pi / 60;
};

class OrientationFilter {
 public:
  explicit OrientationFilter(const FusionParams& params = {});

  // Samples in time order; the first sets the tilt from its accelerometer with yaw 0.
  void update(const ImuSample& sample);
  // The device clock restarted: the next sample integrates no time.
  void restart_time() { time_restarted_ = true; }

  bool initialised() const { return updates_ > 0; }
  const glm::dquat& orientation() const { return orientation_; }
  const glm::dvec3& angular_velocity_rad_s() const { return angular_velocity_; }
  const glm::dvec3& gyro_bias_rad_s() const { return bias_; }
  bool still() const { return level_run_ > params_.still_samples; }
  uint64_t updates() const { return updates_; }
  double last_time_s() const { return last_time_s_; }
  const FusionParams& params() const { return params_; }

 private:
  void learn_while_still(const ImuSample& s, double dt_s);
  void correct(double rate_rad_s, double dt_s);
  void rotate_world(const glm::dquat& correction);

  FusionParams params_;
  glm::dquat orientation_{1, 0, 0, 0};
  glm::dvec3 angular_velocity_{0};
  glm::dvec3 bias_{0};
  uint64_t bias_samples_ = 0;
  uint64_t updates_ = 0;
  double last_time_s_ = 0;
  bool time_restarted_ = false;
  int level_run_ = 0;
  std::vector<glm::dvec3> world_accel_;  // ring of the last accel_mean_samples
  size_t world_accel_next_ = 0;
  // The error still to remove: a world-frame tilt rotation, and the yaw against the magnetic reference.
  double tilt_error_rad_ = 0;
  glm::dvec3 tilt_axis_{1, 0, 0};
  double yaw_error_rad_ = 0;
  bool heading_set_ = false;
  double heading_rad_ = 0;
};

}  // namespace vrg::tracking
