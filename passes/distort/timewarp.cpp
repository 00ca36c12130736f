#include "passes/distort/timewarp.hpp"

namespace vrg::passes {

Timewarp::Timewarp(gpu::Context& ctx, int slots, const std::array<std::array<float, 4>, 2>& tan_bounds, bool enabled,
                   const std::string& name)
    : enabled_(enabled), ring_(ctx, sizeof(TimewarpBlock), slots, name) {
  for (int e = 0; e < 2; ++e)
    for (int i = 0; i < 4; ++i) block_.tan_bounds[e][i] = tan_bounds[size_t(e)][size_t(i)];
  for (int s = 0; s < slots; ++s) update(s, {});
}

void Timewarp::update(int slot, const graph::FrameInputs& in) {
  glm::dmat3 m(1.0);
  if (in.display_head) {
    const glm::dquat render = in.head ? in.head->orientation : glm::dquat(1, 0, 0, 0);
    m = optics::reprojection_rotation(render, in.display_head->orientation);
  }
  TimewarpBlock b = block_;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) b.rotation[c][r] = float(m[c][r]);
  ring_.write(slot, b);
}

}  // namespace vrg::passes
