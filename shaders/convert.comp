#version 460
#extension GL_GOOGLE_include_directive : require
// Format conversion. A single-channel source is replicated to gray with alpha 1; a single-channel destination keeps
// red. CLAMP01 clamps to [0, 1] first (UNORM stores clamp anyway).
//
// With LAYERED the source is a foveated layer set read in place of its composite (shaders/foveated_layers.glsl,
// docs/foveation.md, "Reading the layers"): the display step of a panel without a lens. The layers are at bindings
// 2-5, finest first, and the workgroups cover the 8x8 tiles of one list (shaders/layer_tiles.glsl); each output
// pixel is the set's sample at its centre, which is the composite's pixel bit for bit outside its blend bands.
// A list whose tiles read one coarse layer alone (ROW_WINDOW > 0) has each invocation write a row of a tile from a
// window of layer texels (shaders/upsample_row.glsl, with the same arithmetic as layer_bilinear): a
// workgroup covers 8 tiles of the list, invocation (x, y) row y of the x-th.
#include "common.glsl"
layout(constant_id = 46) const int ROW_WINDOW = 0;  // > 0: the rows' window, in texels
layout(constant_id = 47) const float ROW_TEXELS_MIN = 0.0;  // and the texels per pixel's bounds at any gaze
layout(constant_id = 48) const float ROW_TEXELS_MAX = 1.0;
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(constant_id = 0) const bool SINGLE_CHANNEL_SRC = false;
layout(constant_id = 1) const bool CLAMP01 = false;
#ifdef LAYERED
#define LAYER_BINDING 2
#define TILES_BINDING 6
#include "layer_reader.glsl"
#else
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
#endif

#ifdef LAYERED
// One row of 8 pixels of a tile from layer LAYER_ONLY (ROW_WINDOW > 0).
#define UPSAMPLE_WINDOW (ROW_WINDOW > 0 ? ROW_WINDOW : 1)
#define UPSAMPLE_TEXELS_MIN ROW_TEXELS_MIN
#define UPSAMPLE_TEXELS_MAX ROW_TEXELS_MAX
vec4 row_texel(ivec2 p) { return layer_texel(max(LAYER_ONLY, 0), p); }
void row_store(ivec2 p, vec4 v) {
  if (SINGLE_CHANNEL_SRC) v = vec4(v.rrr, 1.0);
  if (CLAMP01) v = clamp(v, 0.0, 1.0);
  imageStore(dst, p, v);
}
#include "upsample_row.glsl"

void layer_row() {
  const uint index = gl_WorkGroupID.x * 8 + gl_LocalInvocationID.x;
  if (index >= pc.tile_count) return;
  const uint tile = tiles[pc.tile_first + index];
  const ivec2 out_size = imageSize(dst);
  const int y = int(tile >> 16) * 8 + int(gl_LocalInvocationID.y);
  if (y >= out_size.y) return;
  const int l = max(LAYER_ONLY, 0);
  upsample_row(int(tile & 0xffffu) * 8, out_size.x, y, pc.layer_rect[l], pc.layer_size[l]);
}
#endif

void main() {
#ifdef LAYERED
  if (ROW_WINDOW > 0) {
    layer_row();
    return;
  }
  ivec2 p;
  if (!tile_pixel(pc.tile_first, pc.tile_count, p)) return;
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  vec4 v = layered_sample(vec2(p) + 0.5);
#else
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  vec4 v = imageLoad(src, p);
#endif
  if (SINGLE_CHANNEL_SRC) v = vec4(v.rrr, 1.0);
  if (CLAMP01) v = clamp(v, 0.0, 1.0);
  imageStore(dst, p, v);
}
