#version 460
#extension GL_GOOGLE_include_directive : require
// Anaglyph merge (docs/anaglyph.md): out = clamp(M_L·left + M_R·right, 0, 1) in linear RGB, alpha 1.
// The matrices come from engine/optics/anaglyph.cpp, row by row, as specialization constants: lavapipe reads a push
// constant or uniform again for every 8 pixels, which cost this pass 0.7 copies (docs/platform.md).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D left_eye;
layout(set = 0, binding = 1, IN_FORMAT) uniform readonly image2D right_eye;
layout(set = 0, binding = 2) uniform writeonly image2D dst;
layout(constant_id = 0) const float L00 = 0.0;
layout(constant_id = 1) const float L01 = 0.0;
layout(constant_id = 2) const float L02 = 0.0;
layout(constant_id = 3) const float L10 = 0.0;
layout(constant_id = 4) const float L11 = 0.0;
layout(constant_id = 5) const float L12 = 0.0;
layout(constant_id = 6) const float L20 = 0.0;
layout(constant_id = 7) const float L21 = 0.0;
layout(constant_id = 8) const float L22 = 0.0;
layout(constant_id = 9) const float R00 = 0.0;
layout(constant_id = 10) const float R01 = 0.0;
layout(constant_id = 11) const float R02 = 0.0;
layout(constant_id = 12) const float R10 = 0.0;
layout(constant_id = 13) const float R11 = 0.0;
layout(constant_id = 14) const float R12 = 0.0;
layout(constant_id = 15) const float R20 = 0.0;
layout(constant_id = 16) const float R21 = 0.0;
layout(constant_id = 17) const float R22 = 0.0;

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(dst)))) return;
  const vec3 l = imageLoad(left_eye, p).rgb;
  const vec3 r = imageLoad(right_eye, p).rgb;
  const vec3 c = vec3(dot(vec3(L00, L01, L02), l) + dot(vec3(R00, R01, R02), r),
                      dot(vec3(L10, L11, L12), l) + dot(vec3(R10, R11, R12), r),
                      dot(vec3(L20, L21, L22), l) + dot(vec3(R20, R21, R22), r));
  imageStore(dst, p, vec4(clamp(c, 0.0, 1.0), 1.0));
}
