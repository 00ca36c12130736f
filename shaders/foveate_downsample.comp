#version 460
#extension GL_GOOGLE_include_directive : require
// Box downsample of a foveation layer's region (docs/foveation.md): texel (u, v) of the layer averages the
// source pixels whose centres fall in its footprint, rect.xy + [u, u+1)·k x [v, v+1)·k with k = extent / size
// (>= 1). Only the layer's region is read, at the layer's resolution: the post-process costs what the plan needs.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(push_constant) uniform Push { ivec4 rect; } pc;

void main() {
  const ivec2 size = imageSize(dst);
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t, size))) return;
  const vec2 k = vec2(pc.rect.zw - pc.rect.xy) / vec2(size);
  const vec2 lo = vec2(pc.rect.xy) + vec2(t) * k, hi = lo + k;
  // Pixels i with centre i + 0.5 in [lo, hi).
  const ivec2 first = ivec2(ceil(lo - 0.5)), last = ivec2(ceil(hi - 0.5)) - 1;
  vec4 sum = vec4(0.0);
  for (int y = first.y; y <= last.y; ++y)
    for (int x = first.x; x <= last.x; ++x) sum += imageLoad(src, ivec2(x, y));
  const ivec2 n = max(last - first + 1, ivec2(1));
  imageStore(dst, t, sum / float(n.x * n.y));
}
