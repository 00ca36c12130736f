#version 460
#extension GL_GOOGLE_include_directive : require
// Half resolution for the gather (dof half_res): each half-resolution texel averages its 2x2 color pixels and keeps
// their nearest distance, the largest inverse distance (so a near edge is not pushed back by the far pixels beside
// it).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D color;
layout(set = 0, binding = 1, r32f) uniform readonly image2D inv_distances;
layout(set = 0, binding = 2) uniform writeonly image2D half_color;
layout(set = 0, binding = 3) uniform writeonly image2D half_inv_distances;

void main() {
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t, imageSize(half_color)))) return;
  const ivec2 size = imageSize(color);
  vec4 sum = vec4(0.0);
  float nearest = 0.0;
  int n = 0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      const ivec2 p = 2 * t + ivec2(x, y);
      if (p.x >= size.x || p.y >= size.y) continue;
      sum += imageLoad(color, p);
      nearest = max(nearest, imageLoad(inv_distances, p).r);
      ++n;
    }
  imageStore(half_color, t, sum / float(n));
  imageStore(half_inv_distances, t, vec4(nearest));
}
