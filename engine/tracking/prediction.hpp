// Pose prediction (docs/tracking.md, prediction): the orientation at a later time, extrapolated from the filtered
// body-frame angular velocity, q(t + h) = q(t) ⊗ q(|ω|·h, ω/|ω|), with h limited to a stated horizon.
#pragma once

#include "tracking/pose_source.hpp"

namespace vrg::tracking {

inline constexpr double kDefaultPredictionHorizon_s = 0.050;

// The pose predicted for t_s: h = t_s - sample_time_s, clamped to [0, horizon_s]; predicted_for_s says where the
// clamp left it. A request for a time before the sample gets the sample's own orientation.
TrackedPose predict_pose(const TrackedPose& at_sample, double t_s, double horizon_s);

}  // namespace vrg::tracking
