#version 460
#extension GL_GOOGLE_include_directive : require
// The outermost foveation layer upsampled over the whole image (docs/foveation.md): the one full-screen part
// of the composite, so it is register-blocked (docs/platform.md): each invocation writes BLOCK consecutive pixels of a
// row from a window of WINDOW texels of the two layer rows around it, bilinear, clamp to edge. WINDOW (a
// specialization constant, ceil(BLOCK·texels per pixel) + 2) keeps every loop's trip count constant; each output
// picks its two texels from the window with compare-and-select instead of a dynamic array index, which lavapipe
// would spill to memory.
#include "common.glsl"
#define BLOCK 8
layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const int WINDOW = 4;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D layer;
layout(set = 0, binding = 1) uniform writeonly image2D dst;

void main() {
  const ivec2 display = imageSize(dst);
  const ivec2 size = imageSize(layer);
  const int x0 = int(gl_GlobalInvocationID.x) * BLOCK;
  const int y = int(gl_GlobalInvocationID.y);
  if (x0 >= display.x || y >= display.y) return;
  const vec2 scale = vec2(size) / vec2(display);  // texels per display pixel (<= 1)
  const float ty = (float(y) + 0.5) * scale.y - 0.5;
  const int iy = int(floor(ty));
  const float fy = ty - float(iy);
  const int first = int(floor((float(x0) + 0.5) * scale.x - 0.5));
  vec4 row[WINDOW];  // the two rows blended vertically once per texel
  for (int j = 0; j < WINDOW; ++j) {
    const vec4 a = imageLoad(layer, clamp_to_image(ivec2(first + j, iy), size));
    const vec4 b = imageLoad(layer, clamp_to_image(ivec2(first + j, iy + 1), size));
    row[j] = mix(a, b, fy);
  }
  for (int k = 0; k < BLOCK; ++k) {
    const int x = x0 + k;
    if (x >= display.x) break;
    const float tx = (float(x) + 0.5) * scale.x - 0.5;
    const int i = int(floor(tx)) - first;
    const float fx = tx - floor(tx);
    vec4 left = row[0], right = row[1];
    for (int j = 1; j < WINDOW - 1; ++j)
      if (i == j) {
        left = row[j];
        right = row[j + 1];
      }
    imageStore(dst, ivec2(x, y), mix(left, right, fx));
  }
}
