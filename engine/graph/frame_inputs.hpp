// What changes from one frame of a compiled graph to the next (docs/live.md): the frame's index and time, the head
// pose and each eye's gaze. Every pass's per-frame hook sees them before the frame is recorded or submitted. The
// default inputs (no head pose, no gaze) are the graph as written: its scene viewer and its passes' `gaze`
// parameters, so they reproduce the images of a single offline frame exactly.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include <glm/glm.hpp>

#include "optics/head_pose.hpp"

namespace vrg::graph {

struct FrameInputs {
  long long frame = 0;
  double time_s = 0;  // of the frame's display; scene objects animate by frame index (scene frame_time_s)
  // The head in the scene viewer's rest frame (optics/head_pose.hpp); none: the rest pose.
  std::optional<optics::HeadPose> head;
  // Where each eye looks, [left, right] (a mono pass uses left), in normalised coordinates of the eye's image:
  // u right and v down in [0, 1]. None: the pass's own `gaze` parameter (or its default, the image centre).
  std::array<std::optional<glm::dvec2>, 2> gaze;
  // When the pose was measured (a tracker sample), for latency statistics; NaN when it was not measured.
  double pose_sample_time_s = std::numeric_limits<double>::quiet_NaN();
  // Rotational timewarp (docs/hmdview.md): the pose the frame will be seen at. A distort pass with `timewarp`
  // rotates its samples from `head` to it. `late_head`, when given, is called just before the late steps (the
  // distortion) are submitted, after the rest of the frame has finished, and its pose becomes display_head.
  std::optional<optics::HeadPose> display_head;
  std::function<std::optional<optics::HeadPose>()> late_head;
};

}  // namespace vrg::graph
