// The tile lists of a layer-set reader (passes/foveated_raster/layer_tiles.hpp) at binding TILES_BINDING (the
// includer's): each entry a tile's x | y << 16 in 8x8 tiles of the reader's output, one workgroup per tile. A
// dispatch is one row of workgroups over the list's entries from its push constants' first (a long list is
// dispatched in parts, passes/foveated_raster/layer_tiles.cpp).
layout(set = 0, binding = TILES_BINDING, std430) readonly buffer Tiles { uint tiles[]; };

// The output pixel of this invocation, for the list of `count` tiles starting at `first`; false past its end.
bool tile_pixel(uint first, uint count, out ivec2 q) {
  const uint index = gl_WorkGroupID.x;
  if (index >= count) return false;
  const uint tile = tiles[first + index];
  q = ivec2(tile & 0xffffu, tile >> 16) * 8 + ivec2(gl_LocalInvocationID.xy);
  return true;
}
