#version 460
#extension GL_GOOGLE_include_directive : require
// One direction of the separable Gaussian, register-blocked (docs/platform.md: shared memory is slow on lavapipe; one
// invocation computing BLOCK outputs along the blur direction from BLOCK + 2·RADIUS loads is the fast shape).
// BLOCK is a compile-time constant so the accumulators and a sliding window of BLOCK input texels stay in
// registers (the inner loops unroll): each tap t costs one image load, one weight load and BLOCK multiply-adds.
// RADIUS is a specialization constant. Clamp-to-edge addressing.
// The vertical pass runs one row of 64 invocations per workgroup: with 8x8 workgroups each group's stores and loads
// spread over 32 to 48 rows, and the pass cost 2.5 copies instead of 1.4 (docs/platform.md).
#include "common.glsl"
#define BLOCK 4
#if AXIS_X
layout(local_size_x = 8, local_size_y = 8) in;
#else
layout(local_size_x = 64, local_size_y = 1) in;
#endif
layout(constant_id = 0) const int RADIUS = 8;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
// tap(t) = w(|t - RADIUS|), in the x of entry t (no dynamic component select), t in [0, 2·RADIUS].
layout(set = 0, binding = 2, std140) uniform Weights { vec4 w[1024]; } weights;

float tap(int t) { return weights.w[t].x; }

void main() {
  const ivec2 size = imageSize(src);
#if AXIS_X
  const ivec2 base = ivec2(int(gl_GlobalInvocationID.x) * BLOCK, int(gl_GlobalInvocationID.y));
  const ivec2 axis = ivec2(1, 0);
#else
  const ivec2 base = ivec2(int(gl_GlobalInvocationID.x), int(gl_GlobalInvocationID.y) * BLOCK);
  const ivec2 axis = ivec2(0, 1);
#endif
  if (base.x >= size.x || base.y >= size.y) return;
  vec4 acc[BLOCK];
  vec4 window[BLOCK];  // window[k] = src[base + k + t - RADIUS] at tap t
  for (int k = 0; k < BLOCK; ++k) {
    acc[k] = vec4(0.0);
    window[k] = imageLoad(src, clamp_to_image(base + axis * (k - RADIUS), size));
  }
  for (int t = 0; t <= 2 * RADIUS; ++t) {
    const float w = tap(t);
    for (int k = 0; k < BLOCK; ++k) acc[k] += w * window[k];
    for (int k = 0; k < BLOCK - 1; ++k) window[k] = window[k + 1];
    window[BLOCK - 1] = imageLoad(src, clamp_to_image(base + axis * (t + BLOCK - RADIUS), size));
  }
  for (int k = 0; k < BLOCK; ++k) {
    const ivec2 p = base + axis * k;
    if (p.x < size.x && p.y < size.y) imageStore(dst, p, acc[k]);
  }
}
