#version 460
#extension GL_GOOGLE_include_directive : require
// Lens distortion and chromatic-aberration correction (docs/distortion.md): one eye's half of the panel image,
// pre-warped (barrel) around its lens centre. Panel pixel p of the eye at normalised radius r from the lens centre
// samples the eye's rendered image at radius s_c·r·g(r) for channel c (bilinear, black outside the rendered field).
// The rendered image covers the eye's viewport, or the wider field of a raster pass with `target: distortion`;
// to_image maps viewport pixels into it. The model's numbers come from engine/optics/distortion.cpp; the shader
// stays generic.
//
// Each eye is its own dispatch, with its image at binding 0 and EYE fixed for the pipeline: lavapipe runs both sides
// of a branch, so a shader choosing between two eye images per pixel paid every load twice (docs/platform.md).
//
// With LAYERED, the eye's image is a foveated layer set read in place of its composite (shaders/foveated_layers.glsl):
// the layers at bindings 4-7, finest first, the set's squares in the push constants. Its workgroups then cover the
// tiles of a list (binding 8, passes/foveated_raster/layer_tiles.hpp), each tile's x | y << 16 in 8x8 tiles of the viewport.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
#ifdef LAYERED
#define LAYER_BINDING 4
#define TILES_BINDING 8
#include "layer_reader.glsl"
#else
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D eye_image;
#endif
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(constant_id = 33) const int EYE = 0;  // 0 left (the panel's left half), 1 right
#ifdef USE_LUT
// method: lut: the sample positions interpolated from the LUT (shaders/distort_lut.comp) instead of the model.
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D lut;
layout(constant_id = 0) const int LUT_N = 32;
#define TIMEWARP_BINDING 3
#else
#define TIMEWARP_BINDING 2
#endif
#include "distort.glsl"
#include "timewarp.glsl"

float bilinear_channel(vec2 pos, ivec2 size, int c) {
  // Black outside the rendered field: a sample must land inside the image.
  if (any(lessThan(pos, vec2(0.0))) || any(greaterThan(pos, vec2(size)))) return 0.0;
#ifdef LAYERED
  return layered_sample(pos)[c];
#else
  const vec2 t = pos - 0.5;
  const ivec2 i = ivec2(floor(t));
  const vec2 f = t - vec2(i);
  const vec4 a = imageLoad(eye_image, clamp_to_image(i, size));
  const vec4 b = imageLoad(eye_image, clamp_to_image(i + ivec2(1, 0), size));
  const vec4 d = imageLoad(eye_image, clamp_to_image(i + ivec2(0, 1), size));
  const vec4 e = imageLoad(eye_image, clamp_to_image(i + ivec2(1, 1), size));
  return mix(mix(a, b, f.x), mix(d, e, f.x), f.y)[c];
#endif
}

void main() {
#ifdef LAYERED
  ivec2 q;
  if (!tile_pixel(pc.tile_first, pc.tile_count, q)) return;
#else
  const ivec2 q = ivec2(gl_GlobalInvocationID.xy);  // the pixel in this eye's viewport
#endif
  if (any(greaterThanEqual(q, ivec2(VIEWPORT_PX)))) return;
#ifdef LAYERED
  const ivec2 eye_size = LAYERS_IMAGE;
#else
  const ivec2 eye_size = imageSize(eye_image);
#endif
  const vec2 local = vec2(q) + 0.5;
  vec3 c;
#ifdef USE_LUT
  // The LUT holds rendered-image positions already.
  const vec2 gp = local / VIEWPORT_PX * float(LUT_N - 1);
  const ivec2 gi = clamp(ivec2(floor(gp)), ivec2(0), ivec2(LUT_N - 2));
  const vec2 f = gp - vec2(gi);
  const ivec2 o = ivec2(EYE == 1 ? LUT_N : 0, 0), b = ivec2(0, LUT_N);
  const vec4 a0 = imageLoad(lut, o + gi), a1 = imageLoad(lut, o + gi + ivec2(1, 0));
  const vec4 a2 = imageLoad(lut, o + gi + ivec2(0, 1)), a3 = imageLoad(lut, o + gi + ivec2(1, 1));
  const vec4 rg = mix(mix(a0, a1, f.x), mix(a2, a3, f.x), f.y);
  const vec4 b0 = imageLoad(lut, o + b + gi), b1 = imageLoad(lut, o + b + gi + ivec2(1, 0));
  const vec4 b2 = imageLoad(lut, o + b + gi + ivec2(0, 1)), b3 = imageLoad(lut, o + b + gi + ivec2(1, 1));
  const vec2 bl = mix(mix(b0, b1, f.x), mix(b2, b3, f.x), f.y).xy;
  c.r = bilinear_channel(timewarp(rg.xy, EYE, vec2(eye_size)), eye_size, 0);
  c.g = bilinear_channel(timewarp(rg.zw, EYE, vec2(eye_size)), eye_size, 1);
  c.b = bilinear_channel(timewarp(bl, EYE, vec2(eye_size)), eye_size, 2);
#else
  const vec2 centre = centre_px(EYE);
  const vec4 field = to_image(EYE);
  const vec2 d = local - centre;
  const float r = length(d) * PX_TO_R;
  const float g = warp_factor(r);
  for (int ch = 0; ch < 3; ++ch) {
    // `precise` keeps the order of operations written: with the numbers as specialization constants the compiler
    // would otherwise reassociate them and round differently.
    precise const vec2 s = centre + d * (g * CHANNEL_SCALE[ch]);  // viewport pixels
    precise const vec2 pos = (s - field.xy) * field.zw;
    c[ch] = bilinear_channel(timewarp(pos, EYE, vec2(eye_size)), eye_size, ch);
  }
#endif
  imageStore(dst, q + ivec2(EYE * int(VIEWPORT_W), 0), vec4(c, 1.0));
}
