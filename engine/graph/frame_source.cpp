#include "graph/frame_source.hpp"

#include <cmath>

#include "core/diagnostics.hpp"

namespace vrg::graph {

FrameSource::FrameSource(const FrameSourceOptions& o, PoseProvider provider) : fps_(o.fps), provider_(std::move(provider)) {
  if (!(std::isfinite(o.fps) && o.fps > 0 && o.fps <= 10000))
    throw InputError("--fps must be a frame rate from 0 to 10000 frames per second, got " + std::to_string(o.fps));
  const int heads = int(o.motion.has_value()) + int(o.pose_path.has_value()) + int(bool(provider_));
  if (heads > 1) throw InputError("give one head motion: --motion, --pose-path or --tracker, not several");
  if (o.motion) motion_ = scene::parse_motion(*o.motion);
  if (o.pose_path) poses_ = scene::PosePath::read(*o.pose_path);
  if (o.gaze_path) gaze_ = scene::GazePath::read(*o.gaze_path);
}

FrameInputs FrameSource::frame(long long index) const {
  FrameInputs in;
  in.frame = index;
  in.time_s = double(index) / fps_;
  if (motion_) in.head = scene::motion_pose(*motion_, in.time_s);
  if (poses_) in.head = poses_->at(in.time_s);
  if (provider_)
    if (const auto p = provider_(in.time_s)) {
      in.head = p->pose;
      in.pose_sample_time_s = p->sample_time_s;
    }
  if (gaze_) {
    const auto g = gaze_->at(in.time_s);
    in.gaze = {g[0], g[1]};
  }
  return in;
}

}  // namespace vrg::graph
