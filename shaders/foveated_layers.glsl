// A foveated layer set read in place of its composite (docs/foveation.md, "Reading the layers"): what a bilinear
// sample of foveated_raster's composited image at `pos` would see, taken from the layers themselves. The outermost
// layer covers the whole image; each inner layer, finer, is blended over it across blend_px inside the edges of its
// square that are not the image's border, as shaders/foveate_composite.comp does, but at the sample position
// instead of at pixel centres, and each layer is sampled bilinearly at that position in its own texels. The full-size
// fovea (one texel per image pixel, drawn over its square only) is read at the image's own pixels, clamped to its
// square, so inside the fovea the sample is the composite's bit for bit.
//
// Before including it, the includer defines `vec4 layer_texel(int i, ivec2 texel)`, a load from layer i (a storage
// image in a compute shader, a texture in a fragment shader), and declares its push-constant block `pc` with
// LAYER_SET_MEMBERS (shaders/layer_set.glsl) in it.
layout(constant_id = 40) const int LAYERS = 1;          // layers in the set, the fovea included (1..4)
layout(constant_id = 41) const bool FOVEA_FULL = false;  // layer 0 is a full-size image read at image pixels
layout(constant_id = 42) const float LAYERS_BLEND_PX = 16.0;
layout(constant_id = 43) const int LAYERS_IMAGE_W = 1;  // the composite's size
layout(constant_id = 44) const int LAYERS_IMAGE_H = 1;
// >= 0: every sample of this pipeline reads that layer alone, with weight 1 (a reader that sorted its work by
// which layers it needs, passes/foveated_raster/layer_tiles.hpp); -1: each sample blends what covers it.
layout(constant_id = 45) const int LAYER_ONLY = -1;
// >= 0: every sample of this pipeline needs only this layer blended over the next coarser one, which weighs 1 under
// it (a tile in the layer's band, passes/foveated_raster/layer_tiles.hpp: tile_pair); the same values as the
// whole set's blend there, from two layers' loads instead of every layer's.
layout(constant_id = 49) const int LAYER_PAIR = -1;
const ivec2 LAYERS_IMAGE = ivec2(LAYERS_IMAGE_W, LAYERS_IMAGE_H);

vec4 layer_bilinear(int i, vec2 pos) {
  const ivec4 r = pc.layer_rect[i];
  vec2 t;
  ivec2 lo = ivec2(0), hi = pc.layer_size[i] - 1;
  if (i == 0 && FOVEA_FULL) {
    t = pos - 0.5;
    lo = r.xy, hi = r.zw - 1;
  } else {
    const vec2 scale = vec2(pc.layer_size[i]) / vec2(r.zw - r.xy);  // as shaders/foveate_composite.comp
    t = (pos - vec2(r.xy)) * scale - 0.5;
  }
  const ivec2 a = ivec2(floor(t));
  const vec2 f = t - vec2(a);
  const vec4 c00 = layer_texel(i, clamp(a, lo, hi)), c10 = layer_texel(i, clamp(a + ivec2(1, 0), lo, hi));
  const vec4 c01 = layer_texel(i, clamp(a + ivec2(0, 1), lo, hi)), c11 = layer_texel(i, clamp(a + ivec2(1, 1), lo, hi));
  return mix(mix(c00, c01, f.y), mix(c10, c11, f.y), f.x);  // vertical first, as the composite does
}

// How much inner layer i covers `pos`: 0 outside its square, rising across the blend band inside its edges to 1.
float layer_weight(int i, vec2 pos) {
  const ivec4 r = pc.layer_rect[i];
  if (any(lessThan(pos, vec2(r.xy))) || any(greaterThanEqual(pos, vec2(r.zw)))) return 0.0;
  const float d = inner_edge_distance(pos, r, LAYERS_IMAGE);
  return d < LAYERS_BLEND_PX ? smoothstep(0.0, LAYERS_BLEND_PX, d) : 1.0;
}

// Layer i blended over `c` at `pos`, when it is an inner layer of the set.
vec4 over(vec4 c, int i, vec2 pos) {
  if (i > LAYERS - 2) return c;
  const float w = layer_weight(i, pos);
  // At full weight the finer layer alone, as the composite writes it: mix(c, f, 1) would round through c, and an
  // infinite c (the background of an infinite view depth) would make it NaN.
  if (w <= 0.0) return c;
  const vec4 f = layer_bilinear(i, pos);
  return w >= 1.0 ? f : mix(c, f, w);
}

// pos: image pixels (a pixel's centre at +0.5), inside the image. Every layer index is a constant once the pipeline
// is specialised, so each load names its image (a loop over the layers, or a layer picked per sample, was 2.5 to
// 7 times slower on lavapipe: docs/foveation.md).
vec4 layered_sample(vec2 pos) {
  if (LAYER_ONLY >= 0) return layer_bilinear(max(LAYER_ONLY, 0), pos);
  if (LAYER_PAIR >= 0) return over(layer_bilinear(min(LAYER_PAIR + 1, LAYERS - 1), pos), max(LAYER_PAIR, 0), pos);
  const vec4 c = layer_bilinear(LAYERS - 1, pos);
  return over(over(over(c, 2, pos), 1, pos), 0, pos);
}
