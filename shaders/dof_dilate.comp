#version 460
#extension GL_GOOGLE_include_directive : require
// The largest circle of confusion over each tile's neighbourhood: a pixel's gather reaches at most max_radius_px
// (<= 16) pixels, so the 3x3 tiles around it hold every disc that can cover it. Tiles whose neighbourhood blurs
// (at least half a pixel) are appended to the list the gather is dispatched over; the rest keep the sharp copy.
#include "common.glsl"
#define TILE_LIST_BINDING 2
#include "dof_tiles.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D tiles;
layout(set = 0, binding = 1) uniform writeonly image2D near_tiles;

void main() {
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(tiles);
  if (any(greaterThanEqual(t, size))) return;
  float worst = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) worst = max(worst, imageLoad(tiles, clamp_to_image(t + ivec2(x, y), size)).r);
  imageStore(near_tiles, t, vec4(worst));
  if (worst >= 0.5) append_tile(t);
}
