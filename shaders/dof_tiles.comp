#version 460
#extension GL_GOOGLE_include_directive : require
// Tile classification for the gather (REFERENCE.md section 6, Jimenez 2014): the largest circle of confusion in each
// 16x16 tile, from depth alone, so in-focus tiles can be copied without gathering. It also writes each pixel's
// distance (mm, +inf for far) as r32f, so the gather reads distances with imageLoad instead of a sampled fetch of
// the depth buffer per tap (on lavapipe a sampled fetch in a compute shader costs several imageLoads).
#include "common.glsl"
#define FOCUS_BINDING 3
#include "dof.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform writeonly image2D tiles;  // r32f, one texel per 16x16 tile
layout(set = 0, binding = 2) uniform writeonly image2D distances;  // r32f, one texel per pixel

void main() {
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(t, imageSize(tiles)))) return;
  const ivec2 size = textureSize(depth_tex, 0);
  const float inv_focus = inverse_focus(size);
  float worst = 0.0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const ivec2 p = t * 16 + ivec2(x, y);
      if (p.x < size.x && p.y < size.y) {
        const float z = distance_at(p, size);
        imageStore(distances, p, vec4(z));
        worst = max(worst, coc_px(z, inv_focus));
      }
    }
  imageStore(tiles, t, vec4(worst));
}
