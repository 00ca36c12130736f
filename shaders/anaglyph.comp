#version 460
#extension GL_GOOGLE_include_directive : require
// Anaglyph merge (docs/anaglyph.md): out = clamp(M_L·left + M_R·right, 0, 1) in linear RGB, alpha 1.
// The matrices come from engine/optics/anaglyph.cpp as rows.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D left_eye;
layout(set = 0, binding = 1, IN_FORMAT) uniform readonly image2D right_eye;
layout(set = 0, binding = 2) uniform writeonly image2D dst;
layout(push_constant) uniform Push {
  vec4 left_rows[3];
  vec4 right_rows[3];
} pc;

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  const vec3 l = imageLoad(left_eye, p).rgb;
  const vec3 r = imageLoad(right_eye, p).rgb;
  vec3 c;
  for (int i = 0; i < 3; ++i) c[i] = dot(pc.left_rows[i].xyz, l) + dot(pc.right_rows[i].xyz, r);
  imageStore(dst, p, vec4(clamp(c, 0.0, 1.0), 1.0));
}
