#version 460
#extension GL_GOOGLE_include_directive : require
// The largest circle of confusion over each tile's neighbourhood: a pixel's gather reaches at most max_radius_px
// (<= 16) pixels, so the 3x3 tiles around it hold every disc that can cover it. Tiles whose neighbourhood blurs
// (at least half a pixel) are appended to the list the gather is dispatched over; the rest keep the sharp copy.
// The gather of a listed tile reads distances up to 16 pixels into the tiles around it, so every tile with a listed
// tile among its 3x3 neighbours (its 5x5 neighbourhood blurs) goes on the second list, whose distances the
// distances step writes. A frame in focus lists nothing and writes no distance.
#include "common.glsl"
#define TILE_LIST_BINDING 2
#include "dof_tiles.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform readonly image2D tiles;
layout(set = 0, binding = 1) uniform writeonly image2D near_tiles;
layout(constant_id = 0) const bool LIST_DISTANCES = true;  // false at half resolution: the tiles step writes them all
// samples: spiral. A tile whose gather reach (worst · TILE_SCALE, in the gather's pixels) has a disc of no more
// taps than the spiral, reach + 0.5 < DISC_EDGE, is gathered over the exact disc (list 0), the others over the
// spiral (list 2): each by a pipeline of its own, so the disc's tiles cost exactly what samples: disc costs them.
layout(constant_id = 1) const bool SPIRAL = false;
layout(constant_id = 2) const float DISC_EDGE = 0.0;  // passes/dof: disc_edge_beyond(taps)
layout(constant_id = 3) const float TILE_SCALE = 1.0;  // 0.5 at half resolution

void main() {
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(tiles);
  if (any(greaterThanEqual(t, size))) return;
  float worst = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) worst = max(worst, imageLoad(tiles, clamp_to_image(t + ivec2(x, y), size)).r);
  imageStore(near_tiles, t, vec4(worst));
  if (worst >= 0.5) {
    const bool disc = !SPIRAL || worst * TILE_SCALE + 0.5 < DISC_EDGE;
    append_tile(disc ? 0u : 2u * list_words(size), t);
  }
  if (LIST_DISTANCES) {
    float reach = worst;  // the 3x3 maximum; the ring around it completes the 5x5
    for (int y = -2; y <= 2; ++y)
      for (int x = -2; x <= 2; ++x)
        if (max(abs(x), abs(y)) == 2) reach = max(reach, imageLoad(tiles, clamp_to_image(t + ivec2(x, y), size)).r);
    if (reach >= 0.5) append_tile(list_words(size), t);
  }
}
