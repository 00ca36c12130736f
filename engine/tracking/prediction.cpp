#include "tracking/prediction.hpp"

#include <algorithm>

#include "tracking/orientation.hpp"

namespace vrg::tracking {

TrackedPose predict_pose(const TrackedPose& at_sample, double t_s, double horizon_s) {
  const double h = std::clamp(t_s - at_sample.sample_time_s, 0.0, std::max(0.0, horizon_s));
  TrackedPose out = at_sample;
  out.orientation = glm::normalize(at_sample.orientation * rotation_step(at_sample.angular_velocity_rad_s, h));
  out.predicted_for_s = at_sample.sample_time_s + h;
  return out;
}

}  // namespace vrg::tracking
