#version 460
#extension GL_GOOGLE_include_directive : require
// Tile classification, second half: the largest circle of confusion of each 16x16 tile, from the 16 column maxima
// dof_tiles.comp wrote. The first invocation also empties the three tile lists (dof_dilate.comp fills them).
#include "common.glsl"
#define TILE_LIST_BINDING 2
#include "dof_tiles.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D columns;
layout(set = 0, binding = 1) uniform writeonly image2D tiles;

void main() {
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(tiles);
  if (t == ivec2(0)) {
    for (uint k = 0u; k < 3u; ++k) reset_list(k * list_words(size));
  }
  if (any(greaterThanEqual(t, size))) return;
  const int width = imageSize(columns).x;
  float worst = 0.0;
  for (int x = 0; x < 16; ++x) {
    const int cx = t.x * 16 + x;
    if (cx < width) worst = max(worst, imageLoad(columns, ivec2(cx, t.y)).r);
  }
  imageStore(tiles, t, vec4(worst));
}
