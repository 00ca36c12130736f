#version 460
#extension GL_GOOGLE_include_directive : require
// Tile classification, second half: the largest circle of confusion of each 16x16 tile, from the 16 column maxima
// dof_tiles.comp wrote. The first invocation also empties the list of tiles to gather (dof_dilate.comp fills it).
#include "common.glsl"
#define TILE_LIST_BINDING 2
#include "dof_tiles.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D columns;
layout(set = 0, binding = 1) uniform writeonly image2D tiles;

void main() {
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (t == ivec2(0)) {
    tile_list.groups_x = 0;
    tile_list.groups_y = 1;
    tile_list.groups_z = 1;
    tile_list.count = 0;
  }
  const ivec2 size = imageSize(tiles);
  if (any(greaterThanEqual(t, size))) return;
  const int width = imageSize(columns).x;
  float worst = 0.0;
  for (int x = 0; x < 16; ++x) {
    const int cx = t.x * 16 + x;
    if (cx < width) worst = max(worst, imageLoad(columns, ivec2(cx, t.y)).r);
  }
  imageStore(tiles, t, vec4(worst));
}
