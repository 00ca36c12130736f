#version 460
#extension GL_GOOGLE_include_directive : require
// Tile classification for the gather (docs/dof.md, Jimenez 2014), first half: each invocation walks a
// 1x16 column of a 16x16 tile and writes the column's largest circle of confusion (dof_reduce.comp folds the 16
// columns of a tile). Neighbouring lanes take neighbouring columns, so every load and store of a subgroup is one
// contiguous row.
//
// It also writes each pixel's inverse distance (mm⁻¹, 0 for far) as r32f, so the gather reads them with imageLoad
// instead of a sampled fetch of the depth buffer per tap (on lavapipe a sampled fetch in a compute shader costs
// several imageLoads). With COPY_INPUT it copies the color too: every pixel gets its sharp value here, and the
// gather then overwrites only the tiles that blur, so a frame entirely in focus costs this one pass.
#include "common.glsl"
#define FOCUS_BINDING 3
#include "dof.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform writeonly image2D columns; // r32f, (width, tile rows)
layout(set = 0, binding = 2) uniform writeonly image2D inv_distances;  // r32f, one texel per pixel
#ifdef COPY_INPUT
layout(set = 0, binding = 4, IN_FORMAT) uniform readonly image2D color;
layout(set = 0, binding = 5) uniform writeonly image2D dst;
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
    imageStore(inv_distances, p, vec4(inv_z));
    worst = max(worst, coc_px(inv_z, inv_focus));
#ifdef COPY_INPUT
    imageStore(dst, p, imageLoad(color, p));
#endif
  }
  imageStore(columns, c, vec4(worst));
}
