#version 460
#extension GL_GOOGLE_include_directive : require
// Back to full resolution (dof half_res): pixels whose circle of confusion is under half a pixel stay sharp (the
// full-resolution input), those above one and a half take the half-resolution gather (bilinear), and a smoothstep
// blends in between.
#include "common.glsl"
#define FOCUS_BINDING 5
#include "dof.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1, IN_FORMAT) uniform readonly image2D color;
layout(set = 0, binding = 2, rgba16f) uniform readonly image2D half_dof;
layout(set = 0, binding = 3, r32f) uniform readonly image2D inv_distances;
layout(set = 0, binding = 4) uniform writeonly image2D dst;

void main() {
  const ivec2 size = imageSize(dst);
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, size))) return;
  const vec4 sharp = imageLoad(color, p);
  const float c = coc_px(imageLoad(inv_distances, p).r, inverse_focus());
  if (c < 0.5) {
    imageStore(dst, p, sharp);
    return;
  }
  const ivec2 hs = imageSize(half_dof);
  const vec2 t = (vec2(p) + 0.5) * 0.5 - 0.5;
  const ivec2 i = ivec2(floor(t));
  const vec2 f = t - vec2(i);
  const vec4 a = imageLoad(half_dof, clamp_to_image(i, hs)), b = imageLoad(half_dof, clamp_to_image(i + ivec2(1, 0), hs));
  const vec4 d = imageLoad(half_dof, clamp_to_image(i + ivec2(0, 1), hs)), e = imageLoad(half_dof, clamp_to_image(i + ivec2(1, 1), hs));
  const vec4 blurred = mix(mix(a, b, f.x), mix(d, e, f.x), f.y);
  imageStore(dst, p, mix(sharp, blurred, smoothstep(0.5, 1.5, c)));
}
