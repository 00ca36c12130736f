#version 460
#extension GL_GOOGLE_include_directive : require
// Where dof's color slot is a foveated layer set, its copy step resolves the layers into the output itself
// (passes/foveated_raster/layer_resolve.hpp), and the gather, which overwrites the output's blurred tiles, reads
// the sharp color from a copy of it taken here: over the tiles whose distances the gathers read (the second list
// of dof_dilate.comp, which holds every pixel a gather takes), one workgroup per 16x16 tile.
#include "common.glsl"
#define TILE_LIST_BINDING 2
#include "dof_tiles.glsl"
layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D resolved;  // dof's output, before the gather
layout(set = 0, binding = 1) uniform writeonly image2D sharp;

void main() {
  const ivec2 size = imageSize(resolved);
  const ivec2 t = workgroup_tile(list_words((size + 15) / 16));
  if (t.x < 0) return;  // a group of the last row past the end of the list
  const ivec2 p = t * 16 + ivec2(gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(p, size))) return;
  imageStore(sharp, p, imageLoad(resolved, p));
}
