#include "tracking/fusion.hpp"

#include <algorithm>
#include <cmath>

#include "tracking/orientation.hpp"

namespace vrg::tracking {
namespace {

constexpr glm::dvec3 kUp{0, 1, 0};

double wrap_angle(double a) { return std::remainder(a, 2 * std::numbers::pi); }

// 1 - exp(-dt/tau): the step of a first-order low-pass; 1 when tau is 0.
double low_pass_gain(double dt_s, double tau_s) { return tau_s > 0 ? -std::expm1(-dt_s / tau_s) : 1.0; }

}  // namespace

OrientationFilter::OrientationFilter(const FusionParams& params)
    : params_(params), world_accel_(size_t(std::max(1, params.accel_mean_samples)), glm::dvec3(0)) {}

void OrientationFilter::update(const ImuSample& s) {
  if (updates_ == 0) {
    orientation_ = level_orientation(s.accel_m_s2);
    last_time_s_ = s.device_time_s;
  }
  // Samples of overlapping reports can repeat a time: they integrate nothing.
  const bool restarted = time_restarted_;
  time_restarted_ = false;
  const double dt_s = restarted ? 0.0 : std::clamp(s.device_time_s - last_time_s_, 0.0, params_.max_step_s);
  last_time_s_ = restarted ? s.device_time_s : std::max(last_time_s_, s.device_time_s);

  const glm::dvec3 rate = s.gyro_rad_s - bias_;
  orientation_ = glm::normalize(orientation_ * rotation_step(rate, dt_s));
  angular_velocity_ += (rate - angular_velocity_) * low_pass_gain(dt_s, params_.angular_velocity_time_constant_s);
  ++updates_;

  const bool level = std::abs(glm::length(s.accel_m_s2) - params_.gravity_m_s2) < params_.gravity_tolerance_m_s2 &&
                     glm::length(rate) < params_.still_gyro_rad_s;
  level_run_ = level ? level_run_ + 1 : 0;
  world_accel_[world_accel_next_] = orientation_ * s.accel_m_s2;
  world_accel_next_ = (world_accel_next_ + 1) % world_accel_.size();
  if (still()) learn_while_still(s, dt_s);

  const double share = std::min(1.0, glm::length(rate) / params_.full_correction_gyro_rad_s);
  correct(params_.still_correction_rad_s + (params_.moving_correction_rad_s - params_.still_correction_rad_s) * share,
          dt_s);
}

void OrientationFilter::learn_while_still(const ImuSample& s, double dt_s) {
  // Bias: a plain mean until calibrated, then a slow running average that follows temperature drift.
  if (bias_samples_ < uint64_t(params_.bias_calibration_samples)) {
    ++bias_samples_;
    bias_ += (s.gyro_rad_s - bias_) / double(bias_samples_);
  } else if (glm::length(s.gyro_rad_s - bias_) < params_.bias_still_gyro_rad_s) {
    bias_ += (s.gyro_rad_s - bias_) * low_pass_gain(dt_s, params_.bias_time_constant_s);
  }

  // Tilt: the angle from the mean measured "up" to the world's up, about their common perpendicular.
  glm::dvec3 mean(0);
  for (const glm::dvec3& a : world_accel_) mean += a;
  const double length = glm::length(mean);
  if (length > 0) {
    const glm::dvec3 up = mean / length;
    glm::dvec3 axis = glm::cross(up, kUp);
    const double angle = std::atan2(glm::length(axis), glm::dot(up, kUp));
    // Upside down exactly, "up" and the world's up have no common perpendicular: any horizontal axis turns one into
    // the other (kUp is +y, so x does).
    if (glm::length(axis) < 1e-12) axis = glm::dvec3(1, 0, 0);
    tilt_error_rad_ = angle > params_.tilt_deadband_rad ? angle : 0.0;
    if (tilt_error_rad_ > 0) tilt_axis_ = glm::normalize(axis);
  }

  // Heading: the horizontal magnetic field's direction, against the one seen when the tilt first settled.
  if (!params_.magnetometer || updates_ <= uint64_t(params_.snap_updates)) return;
  const glm::dvec3 field = orientation_ * s.magnetometer_gauss;
  if (std::hypot(field.x, field.z) < 1e-3) return;
  const double heading = std::atan2(field.x, field.z);
  if (!heading_set_) {
    heading_set_ = true;
    heading_rad_ = heading;
  }
  yaw_error_rad_ = wrap_angle(heading - heading_rad_);
}

void OrientationFilter::correct(double rate_rad_s, double dt_s) {
  if (tilt_error_rad_ > 0) {
    const double step = updates_ <= uint64_t(params_.snap_updates) ? tilt_error_rad_
                                                                     : std::min(tilt_error_rad_, rate_rad_s * dt_s);
    rotate_world(glm::angleAxis(step, tilt_axis_));
    tilt_error_rad_ -= step;
  }
  if (yaw_error_rad_ != 0) {
    const double limit = params_.magnetometer_correction_rad_s * dt_s;
    const double step = std::clamp(yaw_error_rad_, -limit, limit);
    rotate_world(glm::angleAxis(-step, kUp));
    yaw_error_rad_ -= step;
  }
}

void OrientationFilter::rotate_world(const glm::dquat& correction) {
  orientation_ = glm::normalize(correction * orientation_);
  // The accelerations seen so far, as the corrected orientation sees them: measured again, the error just removed
  // must not be found a second time.
  for (glm::dvec3& a : world_accel_) a = correction * a;
}

}  // namespace vrg::tracking
