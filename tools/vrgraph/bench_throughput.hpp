// `vrgraph bench`'s live half (docs/live.md): the graph run as a display loop would run it (no per-step timing,
// commands recorded once per slot while nothing changes) with 1, 2, ... frames in flight, alternated in blocks in
// one run so machine drift affects each alike. The frame time is the period between successive submissions in
// steady state, which is what a display sees.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/stats.hpp"
#include "graph/executor.hpp"
#include "graph/frame_source.hpp"
#include "io/image.hpp"

namespace vrg::gpu {
class Context;
}

namespace vrg::tool {

struct ThroughputResult {
  int in_flight = 1;
  graph::Recording recording = graph::Recording::when_changed;
  Summary frame_ms;     // period between successive submissions
  double fps = 0;       // frames over the time they took, the blocks' first frames excluded
  double recorded = 0;  // share of frames whose command buffers were recorded for them
};

// `frames` timed frames for each in-flight count 1..max_in_flight and each recording mode given, in blocks of
// `block` frames, after `warmup` untimed frames of each (a fresh executor's first frames record and allocate).
std::vector<ThroughputResult> measure_throughput(gpu::Context& ctx, const graph::Plan& plan,
                                                 const std::map<std::string, io::ImageF>& inputs,
                                                 const graph::FrameSource& source, int frames, int warmup,
                                                 int max_in_flight, const std::vector<graph::Recording>& recordings,
                                                 int block = 10);

}  // namespace vrg::tool
