#version 460
#extension GL_GOOGLE_include_directive : require
// Each pixel's inverse distance (mm⁻¹, 0 for far) as r32f, so the gather reads them with imageLoad instead of a
// sampled fetch of the depth buffer per tap (on lavapipe a sampled fetch in a compute shader costs several
// imageLoads). Dispatched over the second tile list of dof_dilate.comp, one workgroup per 16x16 tile: only where a
// gather reads them, so a frame in focus writes none (the store would cost half a copy of the image).
#include "common.glsl"
#include "dof.glsl"
#define TILE_LIST_BINDING 2
#include "dof_tiles.glsl"
layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 1) uniform writeonly image2D inv_distances;  // r32f, one texel per pixel

void main() {
  const ivec2 size = depth_size();
  const ivec2 tiles = (size + 15) / 16;
  const ivec2 t = workgroup_tile(list_words(tiles));
  if (t.x < 0) return;  // a group of the last row past the end of the list
  const ivec2 p = t * 16 + ivec2(gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(p, size))) return;
  imageStore(inv_distances, p, vec4(inverse_distance_at(p, size)));
}
