#version 460
#extension GL_GOOGLE_include_directive : require
// A plain copy: the reference cost of any full-screen compute pass (vrgraph bench reports passes against it).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
layout(set = 0, binding = 1) uniform writeonly image2D dst;

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  imageStore(dst, p, imageLoad(src, p));
}
