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
#define DISTORT_LUT_BUILD
#include "distort.glsl"

void main() {
  if (frame.index != 0) return;  // computed once: the history keeps it
  const ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  if (t.x >= 2 * pc.n || t.y >= pc.n) return;
  const int eye = t.x / pc.n;
  const ivec2 g = ivec2(t.x % pc.n, t.y);
  const vec2 local = vec2(g) / float(pc.n - 1) * pc.viewport_px;  // grid points span the viewport edges
  const vec2 centre = eye == 1 ? pc.centre_right_px : pc.centre_left_px;
  const vec4 to_image = eye == 1 ? pc.to_image_right : pc.to_image_left;
  const vec2 d = local - centre;
  const float k = warp_factor(length(d) * pc.px_to_r);
  // Stored in rendered-image pixels.
  const vec2 r = (centre + d * (k * pc.channel_scale.x) - to_image.xy) * to_image.zw;
  const vec2 gr = (centre + d * (k * pc.channel_scale.y) - to_image.xy) * to_image.zw;
  const vec2 b = (centre + d * (k * pc.channel_scale.z) - to_image.xy) * to_image.zw;
  imageStore(lut, t, vec4(r, gr));
  imageStore(lut, t + ivec2(0, pc.n), vec4(b, 0.0, 0.0));
}
