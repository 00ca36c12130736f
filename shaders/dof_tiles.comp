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
#include "common.glsl"
#define FOCUS_BINDING 3
#include "dof.glsl"
layout(local_size_x = 64, local_size_y = 1) in;
layout(set = 0, binding = 1) uniform writeonly image2D columns; // r32f, (width, tile rows)
#ifdef WRITE_DISTANCES
layout(set = 0, binding = 2) uniform writeonly image2D inv_distances;  // r32f, one texel per pixel
#endif

void main() {
  const ivec2 c = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(c, imageSize(columns)))) return;
  const ivec2 size = textureSize(depth_tex, 0);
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
