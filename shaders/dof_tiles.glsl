// The list of tiles the gather works on (passes/dof): a VkDispatchIndirectCommand, whose x counts the tiles, then
// one packed tile coordinate (x | y << 16) per tile. dof_reduce.comp empties it, dof_dilate.comp appends the tiles
// whose neighbourhood blurs, and the gather is dispatched over them with one workgroup per tile.
layout(set = 0, binding = TILE_LIST_BINDING, std430) buffer TileList {
  uint groups_x, groups_y, groups_z;
  uint tile[];
} tile_list;

uint pack_tile(ivec2 t) { return uint(t.x) | (uint(t.y) << 16); }
ivec2 unpack_tile(uint packed) { return ivec2(packed & 0xffffu, packed >> 16); }
