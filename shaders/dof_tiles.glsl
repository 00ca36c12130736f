// The list of tiles the gather works on (passes/dof): a VkDispatchIndirectCommand, the tile count, then one packed
// tile coordinate (x | y << 16) per tile. dof_reduce.comp empties it, dof_dilate.comp appends the tiles whose
// neighbourhood blurs, and the gather is dispatched over them with one workgroup per tile. A dispatch may have at
// most 65535 groups per dimension (the guaranteed maxComputeWorkGroupCount), and a 9000x8000 image has 281250
// tiles, so the groups form rows of ROW_GROUPS: workgroup (x, y) takes tile y·ROW_GROUPS + x, if there is one.
layout(set = 0, binding = TILE_LIST_BINDING, std430) buffer TileList {
  uint groups_x, groups_y, groups_z;
  uint count;
  uint tile[];
} tile_list;

const uint ROW_GROUPS = 32768u;

// Appends tile t, widening the dispatch to cover it.
void append_tile(ivec2 t) {
  const uint i = atomicAdd(tile_list.count, 1u);
  tile_list.tile[i] = uint(t.x) | (uint(t.y) << 16);
  atomicMax(tile_list.groups_x, min(i + 1u, ROW_GROUPS));
  atomicMax(tile_list.groups_y, i / ROW_GROUPS + 1u);
}

// The tile of this workgroup, or -1 past the end of the list.
ivec2 workgroup_tile() {
  const uint i = gl_WorkGroupID.y * ROW_GROUPS + gl_WorkGroupID.x;
  if (i >= tile_list.count) return ivec2(-1);
  const uint packed = tile_list.tile[i];
  return ivec2(packed & 0xffffu, packed >> 16);
}

