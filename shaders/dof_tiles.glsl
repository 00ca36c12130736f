// The lists of tiles the depth of field works on (passes/dof), one after the other in one storage buffer, each
// list_words(tile grid) long: the tiles to gather over the disc (list 0), the tiles whose distances the gathers read
// (list 1), and the tiles to gather over the spiral (list 2, samples: spiral only). A list is
// a VkDispatchIndirectCommand, its tile count, then one packed tile coordinate (x | y << 16) per tile.
// dof_reduce.comp empties them, dof_dilate.comp appends, and each is dispatched with one workgroup per tile. A dispatch
// may have at most 65535 groups per dimension (the guaranteed maxComputeWorkGroupCount), and a 9000x8000 image
// has 281250 tiles, so the groups form rows of ROW_GROUPS: workgroup (x, y) takes tile y·ROW_GROUPS + x, if there is one.
layout(set = 0, binding = TILE_LIST_BINDING, std430) buffer TileLists { uint word[]; } tile_lists;

const uint ROW_GROUPS = 32768u;

// Words a list of a tile grid takes: the dispatch command and count, then a word per tile.
uint list_words(ivec2 tiles) { return 4u + uint(tiles.x * tiles.y); }

void reset_list(uint base) {
  tile_lists.word[base] = 0u;
  tile_lists.word[base + 1u] = 1u;
  tile_lists.word[base + 2u] = 1u;
  tile_lists.word[base + 3u] = 0u;
}

// Appends tile t to the list at `base`, widening its dispatch to cover it.
void append_tile(uint base, ivec2 t) {
  const uint i = atomicAdd(tile_lists.word[base + 3u], 1u);
  tile_lists.word[base + 4u + i] = uint(t.x) | (uint(t.y) << 16);
  atomicMax(tile_lists.word[base], min(i + 1u, ROW_GROUPS));
  atomicMax(tile_lists.word[base + 1u], i / ROW_GROUPS + 1u);
}

// The tile of this workgroup in the list at `base`, or -1 past its end.
ivec2 workgroup_tile(uint base) {
  const uint i = gl_WorkGroupID.y * ROW_GROUPS + gl_WorkGroupID.x;
  if (i >= tile_lists.word[base + 3u]) return ivec2(-1);
  const uint packed = tile_lists.word[base + 4u + i];
  return ivec2(packed & 0xffffu, packed >> 16);
}
