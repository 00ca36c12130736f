#version 460
#extension GL_GOOGLE_include_directive : require
// One layer of the foveation composite (REFERENCE.md section 2), dispatched over that layer's square: the layers
// are composited from the outermost (over the whole image) inward, each inner layer blended over what the outer
// ones wrote, across a band of blend_px inside its edges (edges on the image border are not boundaries). A layer
// with one texel per display pixel is read exactly (texelFetch), so the fovea passes through unchanged; coarser
// layers are upsampled with the sampler's bilinear filter (on lavapipe one filtered fetch costs less than four
// imageLoads).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform sampler2D layer;
layout(set = 0, binding = 1, rgba16f) uniform image2D dst;
layout(push_constant) uniform Push {
  ivec4 rect;      // x0, y0, x1, y1 of the layer's square in display pixels
  float blend_px;  // 0 for the outermost layer: it is written, not blended
} pc;

void main() {
  const ivec2 display = imageSize(dst);
  const ivec2 p = pc.rect.xy + ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, pc.rect.zw))) return;
  const ivec2 size = textureSize(layer, 0);
  const ivec2 extent = pc.rect.zw - pc.rect.xy;
  vec4 c;
  if (size == extent) {
    c = texelFetch(layer, p - pc.rect.xy, 0);
  } else {
    const vec2 uv = (vec2(p - pc.rect.xy) + 0.5) / vec2(extent);
    c = textureLod(layer, uv, 0.0);
  }
  if (pc.blend_px > 0.0) {
    const vec2 q = vec2(p) + 0.5;
    float d = 1e30;
    if (pc.rect.x > 0) d = min(d, q.x - float(pc.rect.x));
    if (pc.rect.y > 0) d = min(d, q.y - float(pc.rect.y));
    if (pc.rect.z < display.x) d = min(d, float(pc.rect.z) - q.x);
    if (pc.rect.w < display.y) d = min(d, float(pc.rect.w) - q.y);
    if (d < pc.blend_px) c = mix(imageLoad(dst, p), c, smoothstep(0.0, pc.blend_px, d));
  }
  imageStore(dst, p, c);
}
