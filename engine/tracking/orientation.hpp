// Orientation math of the tracker (docs/tracking.md, frames and fusion). The head frame is the world frame's
// convention carried by the head: +X right, +Y up, +Z back (the head looks along -Z); orientations map head
// vectors to world vectors (+Y up, right-handed), and a positive yaw turns the head left.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace vrg::tracking {

// The exact rotation of a constant body-frame angular velocity over dt: q(|ω|·dt, ω/|ω|). Applied on the right
// (q ⊗ step) it integrates a gyroscope sample and extrapolates a prediction alike.
glm::dquat rotation_step(const glm::dvec3& angular_velocity_rad_s, double dt_s);

// Yaw about +Y, then pitch about the new +X (positive looks up), then roll about the new +Z (positive tilts the
// head to its left shoulder): q = Ry(yaw)·Rx(pitch)·Rz(roll). Pitch is in [-90°, 90°].
struct YawPitchRoll {
  double yaw_rad = 0, pitch_rad = 0, roll_rad = 0;
};
YawPitchRoll yaw_pitch_roll(const glm::dquat& q);
glm::dquat from_yaw_pitch_roll(const YawPitchRoll& ypr);

// The orientation with yaw 0 whose head frame sees "up" along accel_m_s2 (what an accelerometer at rest
// measures): the tilt alone.
glm::dquat level_orientation(const glm::dvec3& accel_m_s2);

}  // namespace vrg::tracking
