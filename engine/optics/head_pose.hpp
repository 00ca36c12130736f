// The head pose of a live frame and the rotation math that goes with it (docs/live.md, "Head pose").
//
// Frame: the head in the scene viewer's rest frame, right-handed, +Y up, -Z forward (the way the viewer looks at
// rest), +X right; positions in mm. A positive yaw turns the head left (a rotation about +Y). Every eye's view is
// the display profile's eye offset composed with this pose, so the identity pose is the graph as written.
#pragma once

#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace vrg::optics {

struct HeadPose {
  glm::dvec3 position_mm{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // unit quaternion (w, x, y, z): head to rest frame
};

// The head's view (world to head) when the head moves by `pose` from the rest view `rest_view` (world to the
// viewer at rest): V = R(q)^T · T(-p) · V_rest.
glm::dmat4 head_view(const glm::dmat4& rest_view, const HeadPose& pose);

// The rotation of `angle_rad` about the unit `axis`, and its inverse for a non-zero rotation vector
// (axis · angle): the exact quaternion of a constant angular velocity held for a time step.
glm::dquat axis_angle(const glm::dvec3& axis, double angle_rad);
glm::dquat rotation_vector(const glm::dvec3& axis_times_angle_rad);

// Yaw about +Y, then pitch about the new +X (positive looks up), then roll about the new -Z (positive tilts the
// head's top to the right): q = yaw · pitch · roll.
glm::dquat from_yaw_pitch_roll_deg(double yaw_deg, double pitch_deg, double roll_deg);
// The inverse decomposition, (yaw, pitch, roll) in degrees; pitch in [-90, 90].
glm::dvec3 yaw_pitch_roll_deg(const glm::dquat& q);

// The angle between two orientations in degrees, in [0, 180] (q and -q are the same rotation).
double angle_between_deg(const glm::dquat& a, const glm::dquat& b);

// Linear in position, spherical-linear (shortest arc) in orientation; t in [0, 1].
HeadPose interpolate(const HeadPose& a, const HeadPose& b, double t);

// Rotational reprojection (timewarp, docs/hmdview.md): an image rendered with the head at orientation `render`
// shown with the head at `display`. A view direction v of the display-time eye frame is the direction
// R_r^-1 · R_d · v of the render-time eye frame (eye offsets are translations and drop out of a pure rotation).
glm::dmat3 reprojection_rotation(const glm::dquat& render, const glm::dquat& display);
// Where a display-time direction with tan-angles (x, y) (x right, y up, looking down -Z) is in the render-time
// image, as tan-angles; nothing when it points behind the render-time eye.
std::optional<glm::dvec2> reproject_tan(const glm::dmat3& rotation, glm::dvec2 tan_display);

}  // namespace vrg::optics
