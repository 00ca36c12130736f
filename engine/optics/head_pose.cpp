#include "optics/head_pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vrg::optics {
namespace {
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }
}  // namespace

glm::dmat4 head_view(const glm::dmat4& rest_view, const HeadPose& pose) {
  // World from head = world from rest · T(p) · R(q); its inverse is R(q)^T · T(-p) · V_rest.
  const glm::dmat4 rotation_t = glm::dmat4(glm::transpose(glm::mat3_cast(pose.orientation)));
  glm::dmat4 translation(1.0);
  translation[3] = glm::dvec4(-pose.position_mm, 1.0);
  return rotation_t * translation * rest_view;
}

glm::dquat axis_angle(const glm::dvec3& axis, double angle_rad) {
  const double s = std::sin(angle_rad / 2);
  return {std::cos(angle_rad / 2), axis.x * s, axis.y * s, axis.z * s};
}

glm::dquat rotation_vector(const glm::dvec3& v) {
  const double angle = glm::length(v);
  if (angle == 0) return {1, 0, 0, 0};
  return axis_angle(v / angle, angle);
}

glm::dquat from_yaw_pitch_roll_deg(double yaw_deg, double pitch_deg, double roll_deg) {
  return axis_angle({0, 1, 0}, radians(yaw_deg)) * axis_angle({1, 0, 0}, radians(pitch_deg)) *
         axis_angle({0, 0, -1}, radians(roll_deg));
}

glm::dvec3 yaw_pitch_roll_deg(const glm::dquat& q) {
  // R = Ry(yaw)·Rx(pitch)·Rz(-roll): its third column's y is -sin(pitch)... read off the rotated axes.
  const glm::dmat3 r = glm::mat3_cast(glm::normalize(q));
  const glm::dvec3 forward = -r[2];  // where -Z points
  const glm::dvec3 up = r[1];
  const double pitch = std::asin(std::clamp(forward.y, -1.0, 1.0));
  const double yaw = std::atan2(-forward.x, -forward.z);
  // Roll: the head's up against the up it would have with that yaw and pitch and no roll.
  const glm::dmat3 no_roll = glm::mat3_cast(from_yaw_pitch_roll_deg(degrees(yaw), degrees(pitch), 0));
  const double roll = std::atan2(glm::dot(up, no_roll[0]), glm::dot(up, no_roll[1]));
  return {degrees(yaw), degrees(pitch), degrees(roll)};
}

double angle_between_deg(const glm::dquat& a, const glm::dquat& b) {
  const double d = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
  return degrees(2 * std::acos(std::min(1.0, d)));
}

HeadPose interpolate(const HeadPose& a, const HeadPose& b, double t) {
  glm::dquat qb = b.orientation;
  if (glm::dot(a.orientation, qb) < 0) qb = -qb;  // the shorter arc
  return {a.position_mm + (b.position_mm - a.position_mm) * t, glm::normalize(glm::slerp(a.orientation, qb, t))};
}

glm::dmat3 reprojection_rotation(const glm::dquat& render, const glm::dquat& display) {
  return glm::transpose(glm::mat3_cast(glm::normalize(render))) * glm::mat3_cast(glm::normalize(display));
}

std::optional<glm::dvec2> reproject_tan(const glm::dmat3& rotation, glm::dvec2 tan_display) {
  const glm::dvec3 v = rotation * glm::dvec3(tan_display, -1.0);
  if (!(v.z < 0)) return std::nullopt;
  return glm::dvec2(v.x / -v.z, v.y / -v.z);
}

}  // namespace vrg::optics
