// Where a run's frames come from (docs/live.md): the frame rate, the head motion (a built-in motion, a pose path,
// or a pose provider such as a tracker) and the gaze (a gaze path), turned into each frame's FrameInputs. What is
// not given keeps its default: the graph as written.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "graph/frame_inputs.hpp"
#include "scene/motion.hpp"

namespace vrg::graph {

// A head pose for a display time, and when the pose was measured (a tracker's prediction).
struct ProvidedPose {
  optics::HeadPose pose;
  double sample_time_s = 0;
};
using PoseProvider = std::function<std::optional<ProvidedPose>(double display_time_s)>;

struct FrameSourceOptions {
  double fps = 60;                        // frame i is displayed at t = i / fps
  std::optional<std::string> motion;      // --motion SPEC
  std::optional<std::string> pose_path;   // --pose-path FILE
  std::optional<std::string> gaze_path;   // --gaze-path FILE
};

class FrameSource {
 public:
  // Reads the path files; throws vrg::InputError naming the option or the file and line. At most one of motion,
  // pose_path and a pose provider may be given.
  explicit FrameSource(const FrameSourceOptions& options, PoseProvider provider = nullptr);
  FrameInputs frame(long long index) const;
  double fps() const { return fps_; }
  bool moves() const { return bool(motion_) || bool(poses_) || bool(provider_) || bool(gaze_); }

 private:
  double fps_;
  std::optional<scene::Motion> motion_;
  std::optional<scene::PosePath> poses_;
  std::optional<scene::GazePath> gaze_;
  PoseProvider provider_;
};

}  // namespace vrg::graph
