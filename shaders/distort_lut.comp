#version 460
#extension GL_GOOGLE_include_directive : require
// The distortion LUT (distort `method: lut`, as Monado does with a per-channel UV map): at N x N grid points over
// each eye's viewport, where each channel samples the rendered image, in rendered-image pixels. Built on the first
// frame into a history image (kept across frames: the warp depends only on the profile); the distort pass then interpolates it
// bilinearly instead of evaluating the model per pixel. Texel (i, j) of eye e lies at x = e·N + i:
// rgba = (R.x, R.y, G.x, G.y) in the first row block, (B.x, B.y, 0, 0) in the second (y + N).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform writeonly image2D lut;  // rgba32f, 2N x 2N
layout(set = 0, binding = 1, std140) uniform Frame { int index; } frame;
layout(constant_id = 0) const int LUT_N = 32;  // grid points per side
#include "distort.glsl"

void main() {
  if (frame.index != 0) return;  // computed once: the history keeps it
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (t.x >= 2 * LUT_N || t.y >= LUT_N) return;
  const int eye = t.x / LUT_N;
  const ivec2 g = ivec2(t.x % LUT_N, t.y);
  const vec2 local = vec2(g) / float(LUT_N - 1) * VIEWPORT_PX;  // grid points span the viewport edges
  const vec2 centre = centre_px(eye);
  const vec4 field = to_image(eye);
  const vec2 d = local - centre;
  const float k = warp_factor(length(d) * PX_TO_R);
  // Stored in rendered-image pixels. `precise` keeps the order of operations written here: with the numbers as
  // specialization constants the compiler would otherwise reassociate them and round differently.
  precise const vec2 r = (centre + d * (k * CHANNEL_SCALE.x) - field.xy) * field.zw;
  precise const vec2 gr = (centre + d * (k * CHANNEL_SCALE.y) - field.xy) * field.zw;
  precise const vec2 b = (centre + d * (k * CHANNEL_SCALE.z) - field.xy) * field.zw;
  imageStore(lut, t, vec4(r, gr));
  imageStore(lut, t + ivec2(0, LUT_N), vec4(b, 0.0, 0.0));
}
