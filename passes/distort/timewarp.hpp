// The distort pass's rotational reprojection (docs/hmdview.md): per frame, the rotation from the display-time eye
// frame to the render-time one (optics::reprojection_rotation of the frame's render pose and its display pose)
// and each eye's rendered-image frustum, in one slot of a uniform ring read by shaders/timewarp.glsl. Without a
// display pose it is the identity; with `timewarp` off the shaders skip it (a specialization constant).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "gpu/uniform_ring.hpp"
#include "graph/frame_inputs.hpp"
#include "optics/stereo.hpp"

namespace vrg::passes {

struct TimewarpBlock {  // shaders/timewarp.glsl, std140
  float rotation[3][4];    // columns
  float tan_bounds[2][4];  // per eye: left, right, bottom, top over the near distance
};
static_assert(sizeof(TimewarpBlock) == 80);

class Timewarp {
 public:
  // `tan_bounds`: the left and right rendered images' tan-angle bounds (target_tan_bounds).
  Timewarp(gpu::Context& ctx, int slots, const std::array<std::array<float, 4>, 2>& tan_bounds, bool enabled,
           const std::string& name);
  bool enabled() const { return enabled_; }
  const gpu::UniformRing& ring() const { return ring_; }
  // The frame's rotation into slot `slot`: from `head` (the render pose) to `display_head` (its display pose).
  void update(int slot, const graph::FrameInputs& inputs);

 private:
  bool enabled_;
  TimewarpBlock block_{};
  gpu::UniformRing ring_;
};

}  // namespace vrg::passes
