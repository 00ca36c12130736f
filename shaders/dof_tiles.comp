#version 460
#extension GL_GOOGLE_include_directive : require
// Tile classification for the gather (docs/dof.md, Jimenez 2014), first half: each invocation walks a
// 1x16 column of a 16x16 tile and writes the column's largest circle of confusion (dof_reduce.comp folds the 16
// columns of a tile). Neighbouring lanes take neighbouring columns, so every load and store of a subgroup is one
// contiguous row, and a workgroup is one row of 64 columns (workgroups of 8x8 columns spread over 128 rows,
// which lavapipe pays for, docs/platform.md).
//
// The sharp color is copied by a step of its own (a transfer copy where the formats match; the gather then
// overwrites the tiles that blur): on lavapipe this loop with the copy in it, in rows of 64, cost 1.9 copies, the
// classification alone 0.24 (docs/platform.md). With WRITE_DISTANCES (half
// resolution) it writes every pixel's inverse distance (mm⁻¹, 0 for far) as r32f for the half-resolution steps; at
// full resolution dof_distances.comp writes them only where the gather reads them.
//
// With LAYERED_DEPTH the depth is a foveated layer set (shaders/dof.glsl), and a workgroup is one 64x16 block of a
// list passes/dof sorted by the layers the block's pixels read (passes/foveated_raster/layer_tiles.hpp), so most
// blocks read one layer with four loads a pixel instead of blending the whole set (TILES_BINDING: the lists).
#include "common.glsl"
#define FOCUS_BINDING 3
#include "dof.glsl"
layout(local_size_x = 64, local_size_y = 1) in;
layout(set = 0, binding = 1) uniform writeonly image2D columns; // r32f, (width, tile rows)
#ifdef WRITE_DISTANCES
layout(set = 0, binding = 2) uniform writeonly image2D inv_distances;  // r32f, one texel per pixel
#endif

void main() {
#ifdef LAYERED_DEPTH
  const uint index = gl_WorkGroupID.x;
  if (index >= pc.tile_count) return;
  const uint block = tiles[pc.tile_first + index];  // x | y << 16, in blocks of 64x16 pixels
  const ivec2 c = ivec2(int(block & 0xffffu) * 64 + int(gl_LocalInvocationID.x), int(block >> 16));
#else
  const ivec2 c = ivec2(gl_GlobalInvocationID.xy);
#endif
  if (any(greaterThanEqual(c, imageSize(columns)))) return;
  const ivec2 size = depth_size();
  const float inv_focus = inverse_focus();
  const int rows = min(16, size.y - c.y * 16);
  float worst = 0.0;
  for (int y = 0; y < rows; ++y) {
    const ivec2 p = ivec2(c.x, c.y * 16 + y);
    const float inv_z = inverse_distance_at(p, size);
    worst = max(worst, coc_px(inv_z, inv_focus));
#ifdef WRITE_DISTANCES
    imageStore(inv_distances, p, vec4(inv_z));
#endif
  }
  imageStore(columns, c, vec4(worst));
}
