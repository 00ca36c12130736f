#include "tracking/orientation.hpp"

#include <algorithm>
#include <cmath>

namespace vrg::tracking {

glm::dquat rotation_step(const glm::dvec3& w, double dt_s) {
  const double rate = glm::length(w);
  const double half = 0.5 * rate * dt_s;
  // sin(half)/rate, with its limit dt/2 where the rate vanishes.
  const double s = half < 1e-8 ? 0.5 * dt_s * (1.0 - half * half / 6.0) : std::sin(half) / rate;
  return glm::dquat(std::cos(half), w.x * s, w.y * s, w.z * s);
}

YawPitchRoll yaw_pitch_roll(const glm::dquat& q) {
  const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));  // m[column][row]
  // For R = Ry·Rx·Rz: R(1,2) = -sin(pitch), R(0,2)/R(2,2) = tan(yaw), R(1,0)/R(1,1) = tan(roll).
  YawPitchRoll out;
  out.pitch_rad = std::asin(std::clamp(-m[2][1], -1.0, 1.0));
  out.yaw_rad = std::atan2(m[2][0], m[2][2]);
  out.roll_rad = std::atan2(m[0][1], m[1][1]);
  return out;
}

glm::dquat from_yaw_pitch_roll(const YawPitchRoll& a) {
  return glm::angleAxis(a.yaw_rad, glm::dvec3(0, 1, 0)) * glm::angleAxis(a.pitch_rad, glm::dvec3(1, 0, 0)) *
         glm::angleAxis(a.roll_rad, glm::dvec3(0, 0, 1));
}

glm::dquat level_orientation(const glm::dvec3& a) {
  // With yaw 0 the head sees up as R^T·(0,1,0) = (cos p·sin r, cos p·cos r, -sin p).
  YawPitchRoll tilt;
  tilt.pitch_rad = std::atan2(-a.z, std::hypot(a.x, a.y));
  tilt.roll_rad = std::atan2(a.x, a.y);
  return from_yaw_pitch_roll(tilt);
}

}  // namespace vrg::tracking
