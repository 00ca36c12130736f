#version 460
// The graph's image drawn into an image the caller owns, such as a swapchain image (docs/live.md): fitted inside
// the target with its aspect kept (black bars beside it), one texel per pixel when the sizes match, bilinear
// otherwise. Values are clamped to [0, 1] (NaN to 0) and, for an 8-bit UNORM target that is shown as sRGB,
// encoded here with the sRGB transfer function (an _SRGB target encodes in hardware).
layout(set = 0, binding = 0) uniform sampler2D src;  // nearest: the shader filters
layout(push_constant) uniform Push {
  vec2 offset;  // where the image starts in the target, pixels
  vec2 scale;   // source pixels per target pixel
  int exact;    // 1: same size, texel for pixel
} pc;
layout(constant_id = 0) const bool ENCODE_SRGB = false;
layout(location = 0) out vec4 color;

vec3 srgb_encode(vec3 c) {
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

vec4 fetch(ivec2 p, ivec2 size) { return texelFetch(src, clamp(p, ivec2(0), size - 1), 0); }

void main() {
  const ivec2 size = textureSize(src, 0);
  const vec2 s = (gl_FragCoord.xy - pc.offset) * pc.scale;  // source pixel coordinates
  vec4 c = vec4(0.0);
  if (all(greaterThanEqual(s, vec2(0.0))) && all(lessThan(s, vec2(size)))) {
    if (pc.exact != 0) {
      c = fetch(ivec2(s), size);
    } else {
      const vec2 t = s - 0.5;
      const ivec2 i = ivec2(floor(t));
      const vec2 f = t - vec2(i);
      c = mix(mix(fetch(i, size), fetch(i + ivec2(1, 0), size), f.x),
              mix(fetch(i + ivec2(0, 1), size), fetch(i + ivec2(1, 1), size), f.x), f.y);
    }
  }
  c = vec4(isnan(c.r) ? 0.0 : c.r, isnan(c.g) ? 0.0 : c.g, isnan(c.b) ? 0.0 : c.b, 1.0);
  c = clamp(c, 0.0, 1.0);
  color = ENCODE_SRGB ? vec4(srgb_encode(c.rgb), 1.0) : c;
}
