#version 460
#extension GL_GOOGLE_include_directive : require
// One direction of the separable Gaussian for any radius (up to 4095): one output per invocation, a runtime loop.
// Used where the register-blocked shader's full unrolling would be too large.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(set = 0, binding = 2, std140) uniform Weights { vec4 w[1024]; } weights;
layout(push_constant) uniform Push { int radius; } pc;

float weight(int d) { return weights.w[d >> 2][d & 3]; }

void main() {
  const ivec2 size = imageSize(src);
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= size.x || p.y >= size.y) return;
#if AXIS_X
  const ivec2 axis = ivec2(1, 0);
#else
  const ivec2 axis = ivec2(0, 1);
#endif
  vec4 acc = weight(0) * imageLoad(src, p);
  for (int d = 1; d <= pc.radius; ++d) {
    const vec4 a = imageLoad(src, clamp_to_image(p - axis * d, size));
    const vec4 b = imageLoad(src, clamp_to_image(p + axis * d, size));
    acc += weight(d) * (a + b);
  }
  imageStore(dst, p, acc);
}
