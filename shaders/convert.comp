#version 460
#extension GL_GOOGLE_include_directive : require
// Format conversion. A single-channel source is replicated to gray with alpha 1; a single-channel destination keeps
// red. CLAMP01 clamps to [0, 1] first (UNORM stores clamp anyway).
//
// With LAYERED the source is a foveated layer set read in place of its composite (shaders/foveated_layers.glsl,
// docs/foveation.md, "Reading the layers"): the display step of a panel without a lens. The layers are at bindings
// 2-5, finest first, and the workgroups cover the 8x8 tiles of one list (shaders/layer_tiles.glsl); each output
// pixel is the set's sample at its centre, which is the composite's pixel bit for bit inside the fovea.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(constant_id = 0) const bool SINGLE_CHANNEL_SRC = false;
layout(constant_id = 1) const bool CLAMP01 = false;
#ifdef LAYERED
layout(set = 0, binding = 2, IN_FORMAT) uniform readonly image2D layer0;
layout(set = 0, binding = 3, IN_FORMAT) uniform readonly image2D layer1;
layout(set = 0, binding = 4, IN_FORMAT) uniform readonly image2D layer2;
layout(set = 0, binding = 5, IN_FORMAT) uniform readonly image2D layer3;
vec4 layer_texel(int i, ivec2 p) {
  return i == 0 ? imageLoad(layer0, p) : i == 1 ? imageLoad(layer1, p) : i == 2 ? imageLoad(layer2, p) : imageLoad(layer3, p);
}
#include "layer_set.glsl"
layout(push_constant) uniform Push {
  LAYER_SET_MEMBERS
  uint tile_first;  // the list's first entry in `tiles`
  uint tile_count;
} pc;
#define TILES_BINDING 6
#include "layer_tiles.glsl"
#include "foveated_layers.glsl"
#else
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D src;
#endif

void main() {
#ifdef LAYERED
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
