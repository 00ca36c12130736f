#version 460
#extension GL_GOOGLE_include_directive : require
// Lens distortion and chromatic-aberration correction (docs/distortion.md): the panel image with both eyes side
// by side, each pre-warped (barrel) around its lens centre. Panel pixel p of an eye at normalised radius r from
// the lens centre samples that eye's rendered image at radius s_c·r·g(r) for channel c (bilinear, black outside
// the rendered field). The rendered image covers the eye's viewport, or the wider field of a raster pass with
// `target: distortion`; to_image maps viewport pixels into it. The model's numbers come from engine/optics/distortion.cpp; the shader stays generic.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D left_eye;
layout(set = 0, binding = 1, IN_FORMAT) uniform readonly image2D right_eye;
layout(set = 0, binding = 2) uniform writeonly image2D dst;
#ifdef USE_LUT
// method: lut: the sample positions interpolated from the LUT (shaders/distort_lut.comp) instead of the model.
layout(set = 0, binding = 3, rgba32f) uniform readonly image2D lut;
layout(constant_id = 0) const int LUT_N = 32;
#endif
#include "distort.glsl"
#ifdef USE_LUT
#define TIMEWARP_BINDING 4
#else
#define TIMEWARP_BINDING 3
#endif
#include "timewarp.glsl"

float bilinear_channel(bool right, vec2 pos, ivec2 size, int c) {
  // Black outside the rendered field: a sample must land inside the image.
  if (any(lessThan(pos, vec2(0.0))) || any(greaterThan(pos, vec2(size)))) return 0.0;
  const vec2 t = pos - 0.5;
  const ivec2 i = ivec2(floor(t));
  const vec2 f = t - vec2(i);
  vec4 a, b, d, e;
  if (right) {
    a = imageLoad(right_eye, clamp_to_image(i, size));
    b = imageLoad(right_eye, clamp_to_image(i + ivec2(1, 0), size));
    d = imageLoad(right_eye, clamp_to_image(i + ivec2(0, 1), size));
    e = imageLoad(right_eye, clamp_to_image(i + ivec2(1, 1), size));
  } else {
    a = imageLoad(left_eye, clamp_to_image(i, size));
    b = imageLoad(left_eye, clamp_to_image(i + ivec2(1, 0), size));
    d = imageLoad(left_eye, clamp_to_image(i + ivec2(0, 1), size));
    e = imageLoad(left_eye, clamp_to_image(i + ivec2(1, 1), size));
  }
  return mix(mix(a, b, f.x), mix(d, e, f.x), f.y)[c];
}

void main() {
  const ivec2 panel = imageSize(dst);
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, panel))) return;
  const ivec2 eye_size = imageSize(left_eye);
  const int viewport_w = int(pc.viewport_px.x);
  const bool right = p.x >= viewport_w;
  const vec2 local = vec2(p - ivec2(right ? viewport_w : 0, 0)) + 0.5;
  vec3 c;
#ifdef USE_LUT
  // The LUT holds rendered-image positions already.
  const vec2 gp = local / pc.viewport_px * float(LUT_N - 1);
  const ivec2 gi = clamp(ivec2(floor(gp)), ivec2(0), ivec2(LUT_N - 2));
  const vec2 f = gp - vec2(gi);
  const ivec2 o = ivec2(right ? LUT_N : 0, 0), b = ivec2(0, LUT_N);
  const vec4 a0 = imageLoad(lut, o + gi), a1 = imageLoad(lut, o + gi + ivec2(1, 0));
  const vec4 a2 = imageLoad(lut, o + gi + ivec2(0, 1)), a3 = imageLoad(lut, o + gi + ivec2(1, 1));
  const vec4 rg = mix(mix(a0, a1, f.x), mix(a2, a3, f.x), f.y);
  const vec4 b0 = imageLoad(lut, o + b + gi), b1 = imageLoad(lut, o + b + gi + ivec2(1, 0));
  const vec4 b2 = imageLoad(lut, o + b + gi + ivec2(0, 1)), b3 = imageLoad(lut, o + b + gi + ivec2(1, 1));
  const vec2 bl = mix(mix(b0, b1, f.x), mix(b2, b3, f.x), f.y).xy;
  const int eye = right ? 1 : 0;
  c.r = bilinear_channel(right, timewarp(rg.xy, eye, vec2(eye_size)), eye_size, 0);
  c.g = bilinear_channel(right, timewarp(rg.zw, eye, vec2(eye_size)), eye_size, 1);
  c.b = bilinear_channel(right, timewarp(bl, eye, vec2(eye_size)), eye_size, 2);
#else
  const vec2 centre = right ? pc.centre_right_px : pc.centre_left_px;
  const vec4 to_image = right ? pc.to_image_right : pc.to_image_left;
  const vec2 d = local - centre;
  const float r = length(d) * pc.px_to_r;
  const float g = warp_factor(r);
  for (int ch = 0; ch < 3; ++ch) {
    const vec2 s = centre + d * (g * pc.channel_scale[ch]);  // viewport pixels
    c[ch] = bilinear_channel(right, timewarp((s - to_image.xy) * to_image.zw, right ? 1 : 0, vec2(eye_size)), eye_size, ch);
  }
#endif
  imageStore(dst, p, vec4(c, 1.0));
}
