// The tile lists of a layer-set reader (passes/foveated_raster/layer_tiles.hpp) at binding TILES_BINDING (the
// includer's): each entry a tile's x | y << 16 in 8x8 tiles of the reader's output, one workgroup per tile,
// TILE_ROW workgroups per dispatch row.
layout(set = 0, binding = TILES_BINDING, std430) readonly buffer Tiles { uint tiles[]; };
const uint TILE_ROW = 4096;  // passes/foveated_raster/layer_tiles.hpp: kTileRow

// The output pixel of this invocation, for the list of `count` tiles starting at `first`; false past its end.
bool tile_pixel(uint first, uint count, out ivec2 q) {
  const uint index = gl_WorkGroupID.y * TILE_ROW + gl_WorkGroupID.x;
  if (index >= count) return false;
  const uint tile = tiles[first + index];
  q = ivec2(tile & 0xffffu, tile >> 16) * 8 + ivec2(gl_LocalInvocationID.xy);
  return true;
}
