#version 460
#extension GL_GOOGLE_include_directive : require
// A coarse foveation layer upsampled over a rectangle of the image (docs/foveation.md), register-blocked
// (docs/platform.md): each invocation writes BLOCK consecutive pixels of a row from a window of WINDOW texels of the
// two layer rows around it, blended vertically once per texel. WINDOW (a specialization constant,
// ceil(BLOCK·texels per pixel) + 3) keeps every loop's trip count constant; each output picks its two texels from
// the window with compare-and-select instead of a dynamic array index, which lavapipe would spill to memory.
//
// Each pixel is computed exactly as shaders/foveate_composite.comp and the layer readers (foveated_layers.glsl)
// compute it: the same texel position, the same clamp to the layer, vertical then horizontal interpolation. So the
// composite may use either kernel for any pixel. It dispatches this one over the parts of a square that it writes
// without blending (passes/foveated_raster/composite.cpp).
#include "common.glsl"
#define BLOCK 8
layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const int WINDOW = 4;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D layer;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(push_constant) uniform Push {
  ivec4 area;  // the rectangle this dispatch writes: x0, y0, x1, y1
  ivec4 rect;  // the layer's square in display pixels
  ivec2 size;  // the layer's render size this frame (its image may be larger)
} pc;

// The texel coordinate of display coordinate p along one axis (foveate_composite.comp's t), `scale` texels per pixel.
float texel(int p, int origin, float scale) { return (float(p - origin) + 0.5) * scale - 0.5; }

void main() {
  const int x0 = pc.area.x + int(gl_GlobalInvocationID.x) * BLOCK;
  const int y = pc.area.y + int(gl_GlobalInvocationID.y);
  if (x0 >= pc.area.z || y >= pc.area.w) return;
  const vec2 scale = vec2(pc.size) / vec2(pc.rect.zw - pc.rect.xy);
  const float ty = texel(y, pc.rect.y, scale.y);
  const int iy = int(floor(ty));
  const float fy = ty - float(iy);
  const int first = int(floor(texel(x0, pc.rect.x, scale.x)));
  vec4 row[WINDOW];
  for (int j = 0; j < WINDOW; ++j) {
    const vec4 a = imageLoad(layer, clamp_to_image(ivec2(first + j, iy), pc.size));
    const vec4 d = imageLoad(layer, clamp_to_image(ivec2(first + j, iy + 1), pc.size));
    row[j] = mix(a, d, fy);
  }
  for (int k = 0; k < BLOCK; ++k) {
    const int x = x0 + k;
    if (x >= pc.area.z) break;
    const float tx = texel(x, pc.rect.x, scale.x);
    const int ix = int(floor(tx));
    const int i = ix - first;
    const float fx = tx - float(ix);
    vec4 left = row[0], right = row[1];
    for (int j = 1; j < WINDOW - 1; ++j)
      if (i == j) {
        left = row[j];
        right = row[j + 1];
      }
    imageStore(dst, ivec2(x, y), mix(left, right, fx));
  }
}
