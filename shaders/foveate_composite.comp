#version 460
#extension GL_GOOGLE_include_directive : require
// Composite of foveation layers (REFERENCE.md section 2): each display pixel takes the innermost layer whose
// square holds it, blended toward the next layer out over a band of blend_px inside that square's edges (edges
// that lie on the display's border are not boundaries). A layer of sampling factor 1 maps one texel to one display
// pixel and is read directly, so the fovea passes through exactly; coarser layers are sampled bilinearly.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform readonly image2D layer0;
layout(set = 0, binding = 1, rgba16f) uniform readonly image2D layer1;
layout(set = 0, binding = 2, rgba16f) uniform readonly image2D layer2;
layout(set = 0, binding = 3, rgba16f) uniform readonly image2D layer3;
layout(set = 0, binding = 4) uniform writeonly image2D dst;
layout(push_constant) uniform Push {
  ivec4 rect[4];  // x0, y0, x1, y1 of each layer's square in display pixels, inner first
  int count;
  float blend_px;
} pc;

// One binding per layer (unused ones repeat the outermost): descriptor arrays of storage images need a feature
// lavapipe lacks for non-uniform indexing, and j is uniform per branch here anyway.
ivec2 layer_size(int j) {
  switch (j) {
    case 0: return imageSize(layer0);
    case 1: return imageSize(layer1);
    case 2: return imageSize(layer2);
    default: return imageSize(layer3);
  }
}

vec4 load_layer(int j, ivec2 q) {
  switch (j) {
    case 0: return imageLoad(layer0, q);
    case 1: return imageLoad(layer1, q);
    case 2: return imageLoad(layer2, q);
    default: return imageLoad(layer3, q);
  }
}

vec4 bilinear(int j, vec2 display_px) {
  const ivec4 r = pc.rect[j];
  const ivec2 size = layer_size(j);
  // Continuous texel coordinates of this display point in layer j, texel centres at +0.5.
  const vec2 t = (display_px - vec2(r.xy)) * vec2(size) / vec2(r.zw - r.xy) - 0.5;
  const ivec2 i = ivec2(floor(t));
  const vec2 f = t - vec2(i);
  const vec4 a = load_layer(j, clamp_to_image(i, size));
  const vec4 b = load_layer(j, clamp_to_image(i + ivec2(1, 0), size));
  const vec4 c = load_layer(j, clamp_to_image(i + ivec2(0, 1), size));
  const vec4 d = load_layer(j, clamp_to_image(i + ivec2(1, 1), size));
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

vec4 layer_sample(int j, ivec2 p) {
  const ivec4 r = pc.rect[j];
  if (layer_size(j) == r.zw - r.xy) return load_layer(j, p - r.xy);  // one texel per pixel
  return bilinear(j, vec2(p) + 0.5);
}

// Distance in pixels from p's centre to the nearest edge of layer j's square that is a boundary.
float edge_distance(int j, ivec2 p, ivec2 display) {
  const ivec4 r = pc.rect[j];
  const vec2 c = vec2(p) + 0.5;
  float d = 1e30;
  if (r.x > 0) d = min(d, c.x - float(r.x));
  if (r.y > 0) d = min(d, c.y - float(r.y));
  if (r.z < display.x) d = min(d, float(r.z) - c.x);
  if (r.w < display.y) d = min(d, float(r.w) - c.y);
  return d;
}

void main() {
  const ivec2 display = imageSize(dst);
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= display.x || p.y >= display.y) return;
  int k = pc.count - 1;
  for (int j = pc.count - 2; j >= 0; --j)
    if (all(greaterThanEqual(p, pc.rect[j].xy)) && all(lessThan(p, pc.rect[j].zw))) k = j;
  vec4 c = layer_sample(k, p);
  if (k < pc.count - 1 && pc.blend_px > 0.0) {
    const float d = edge_distance(k, p, display);
    if (d < pc.blend_px) c = mix(layer_sample(k + 1, p), c, smoothstep(0.0, pc.blend_px, d));
  }
  imageStore(dst, p, c);
}
