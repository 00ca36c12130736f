// `--tracker auto|replay:FILE|VID:PID|PATH` for the commands that run live frames (docs/live.md, docs/tracking.md):
// the headset's fused orientation as the frame's head pose. These frames run on their own clock (frame i at i / fps
// seconds), which a live device's samples are not on, so a live pose is the newest one, read when the frame starts;
// hmdview, which presents to a panel, predicts for each frame's display time instead (tools/hmdview/head_input.hpp).
#pragma once

#include <memory>
#include <string>

#include "graph/frame_source.hpp"
#include "tracking/pose_source.hpp"

namespace vrg::tool {

struct TrackerInput {
  std::unique_ptr<tracking::PoseSource> source;  // null without --tracker
  graph::PoseProvider provider;                  // the pose for a display time
};

// A replay is deterministic: frame i's pose is the recording's orientation predicted for i / fps seconds after its
// first report. A live device gives its newest pose (predicted over the time since its sample). Throws like tracking::open_pose_source.
TrackerInput open_tracker_input(const std::string& spec);

}  // namespace vrg::tool
