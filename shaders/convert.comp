#version 460
#extension GL_GOOGLE_include_directive : require
// Format conversion. A single-channel source is replicated to gray with alpha 1; a single-channel destination keeps
// red. `clamp01` clamps to [0, 1] first (UNORM stores clamp anyway).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(push_constant) uniform Push {
  int single_channel_src;
  int clamp01;
} pc;

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  vec4 v = imageLoad(src, p);
  if (pc.single_channel_src != 0) v = vec4(v.rrr, 1.0);
  if (pc.clamp01 != 0) v = clamp(v, 0.0, 1.0);
  imageStore(dst, p, v);
}
