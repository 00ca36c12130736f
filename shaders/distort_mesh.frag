#version 460
#extension GL_GOOGLE_include_directive : require
// distort `method: mesh`: each channel bilinearly sampled at its interpolated position, black outside the rendered
// field, as distort.comp does per pixel.
#include "common.glsl"
layout(set = 0, binding = 0) uniform sampler2D left_eye;
layout(set = 0, binding = 1) uniform sampler2D right_eye;
layout(location = 0) noperspective in vec2 red;
layout(location = 1) noperspective in vec2 green;
layout(location = 2) noperspective in vec2 blue;
layout(location = 0) out vec4 color;
layout(push_constant) uniform Push { vec2 panel_px; int eye; } pc;
#define TIMEWARP_BINDING 2
#include "timewarp.glsl"

vec4 fetch(ivec2 i, ivec2 size) {
  const ivec2 c = clamp_to_image(i, size);
  return pc.eye == 1 ? texelFetch(right_eye, c, 0) : texelFetch(left_eye, c, 0);
}

float bilinear_channel(vec2 pos, ivec2 size, int c) {
  if (any(lessThan(pos, vec2(0.0))) || any(greaterThan(pos, vec2(size)))) return 0.0;
  const vec2 t = pos - 0.5;
  const ivec2 i = ivec2(floor(t));
  const vec2 f = t - vec2(i);
  return mix(mix(fetch(i, size), fetch(i + ivec2(1, 0), size), f.x),
             mix(fetch(i + ivec2(0, 1), size), fetch(i + ivec2(1, 1), size), f.x), f.y)[c];
}

void main() {
  const ivec2 size = textureSize(left_eye, 0);
  const vec2 s = vec2(size);
  color = vec4(bilinear_channel(timewarp(red, pc.eye, s), size, 0), bilinear_channel(timewarp(green, pc.eye, s), size, 1),
               bilinear_channel(timewarp(blue, pc.eye, s), size, 2), 1.0);
}
