#version 460
#extension GL_GOOGLE_include_directive : require
// The frame's focus (docs/dof.md): the given focus distance, or the distance under the gaze pixel,
// smoothed over time so a gaze sliding across an edge does not make the focus flicker. 1/d_f is smoothed (it is
// finite at infinity): f_n = mix(target, f_{n-1}, smoothing), the history starting at the target on frame 0.
#include "common.glsl"
#include "dof.glsl"
layout(local_size_x = 1) in;
layout(set = 0, binding = 1, r32f) uniform image2D focus_history;
// Per frame (a slot of a uniform ring): the focus pixel follows the frame's gaze.
layout(set = 0, binding = 2, std140) uniform Frame { int index; float smoothing; ivec2 focus_px; } frame;

void main() {
  const float target = target_inverse_focus(frame.focus_px);
  const float previous = imageLoad(focus_history, ivec2(0)).r;
  const float f = frame.index == 0 || isnan(previous) ? target : mix(target, previous, frame.smoothing);
  imageStore(focus_history, ivec2(0), vec4(f));
}
