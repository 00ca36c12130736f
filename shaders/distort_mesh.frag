#version 460
#extension GL_GOOGLE_include_directive : require
// distort `method: mesh`: each channel bilinearly sampled at its interpolated position, black outside the rendered
// field, as distort.comp does per pixel.
//
// With LAYERED, each eye is drawn by a pipeline of its own whose eye image is a foveated layer set read in place of
// its composite (shaders/foveated_layers.glsl): the layers at bindings 3-6, finest first, the set's squares in the
// push constants after the vertex shader's.
#include "common.glsl"
layout(location = 0) noperspective in vec2 red;
layout(location = 1) noperspective in vec2 green;
layout(location = 2) noperspective in vec2 blue;
layout(location = 0) out vec4 color;
#define TIMEWARP_BINDING 2
#include "timewarp.glsl"
#ifdef LAYERED
#include "layer_set.glsl"
layout(push_constant) uniform Push { vec2 panel_px; int eye; layout(offset = 16) LAYER_SET_MEMBERS } pc;
layout(set = 0, binding = 3) uniform sampler2D layer0;
layout(set = 0, binding = 4) uniform sampler2D layer1;
layout(set = 0, binding = 5) uniform sampler2D layer2;
layout(set = 0, binding = 6) uniform sampler2D layer3;
vec4 layer_texel(int i, ivec2 p) {
  return i == 0   ? texelFetch(layer0, p, 0)
         : i == 1 ? texelFetch(layer1, p, 0)
         : i == 2 ? texelFetch(layer2, p, 0)
                  : texelFetch(layer3, p, 0);
}
#include "foveated_layers.glsl"
#else
layout(set = 0, binding = 0) uniform sampler2D left_eye;
layout(set = 0, binding = 1) uniform sampler2D right_eye;
layout(push_constant) uniform Push { vec2 panel_px; int eye; } pc;
vec4 fetch(ivec2 i, ivec2 size) {
  const ivec2 c = clamp_to_image(i, size);
  return pc.eye == 1 ? texelFetch(right_eye, c, 0) : texelFetch(left_eye, c, 0);
}
#endif

float bilinear_channel(vec2 pos, ivec2 size, int c) {
  if (any(lessThan(pos, vec2(0.0))) || any(greaterThan(pos, vec2(size)))) return 0.0;
#ifdef LAYERED
  return layered_sample(pos)[c];
#else
  const vec2 t = pos - 0.5;
  const ivec2 i = ivec2(floor(t));
  const vec2 f = t - vec2(i);
  return mix(mix(fetch(i, size), fetch(i + ivec2(1, 0), size), f.x),
             mix(fetch(i + ivec2(0, 1), size), fetch(i + ivec2(1, 1), size), f.x), f.y)[c];
#endif
}

void main() {
#ifdef LAYERED
  const ivec2 size = LAYERS_IMAGE;
#else
  const ivec2 size = textureSize(left_eye, 0);
#endif
  const vec2 s = vec2(size);
  color = vec4(bilinear_channel(timewarp(red, pc.eye, s), size, 0), bilinear_channel(timewarp(green, pc.eye, s), size, 1),
               bilinear_channel(timewarp(blue, pc.eye, s), size, 2), 1.0);
}
