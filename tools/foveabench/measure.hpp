// Real layered rendering against full resolution, frames alternated so machine drift affects both alike.
#pragma once

#include <string>

#include "bench_types.hpp"
#include "gpu/context.hpp"

namespace vrg::fovea {

// The plan the foveated_raster pass of `options` uses for slope m (the pass's own planner).
optics::FoveationPlan plan_for(const Options& options, double m);

Measurement measure(gpu::Context& ctx, const Options& options, double m, const optics::FoveationPlan& plan);

// --gaze-path: options.frames frames of the gaze path (after options.warmup frames at its start), the full and the
// layered render alternated frame by frame with the same inputs, each layered frame compared with the full one
// over that frame's own layer squares.
std::vector<GazeFrame> measure_moving_gaze(gpu::Context& ctx, const Options& options, double m);

}  // namespace vrg::fovea
