#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred shading (docs/shading.md, "Deferred shading"): one invocation per pixel of the drawn area shades the
// surface the G-buffer pass left there, with the same Blinn-Phong as the forward fragment shader, so every visible
// pixel is shaded exactly once whatever the size of the triangles that cover it. Pixels no surface covers get the
// forward pass's clear values.
#define SCENE_OWN_PUSH
#include "scene.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D position_object;  // xyz world position, w object (-1: none)
layout(set = 0, binding = 2, rgba32f) uniform readonly image2D normal_depth;     // xyz unit normal, w view depth
layout(set = 0, binding = 3) uniform writeonly image2D color;
layout(set = 0, binding = 4) uniform writeonly image2D view_depth;  // written only when VIEW_DEPTH
layout(constant_id = 3) const bool VIEW_DEPTH = false;
// FILL: texels no reader needs (a finer foveation layer covers them: SceneRenderer's hole) get zeros, never
// shown, without reading the G-buffer (a pipeline of its own: lavapipe would pay a branch's both sides).
layout(constant_id = 4) const bool FILL = false;
layout(push_constant) uniform Push {
  ivec2 origin;  // the drawn area in the images
  ivec2 size;
  float far_depth;  // the view depth where nothing was drawn
} pc;

void main() {
  const ivec2 local = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(local, pc.size))) return;
  const ivec2 p = pc.origin + local;
  if (FILL) {
    imageStore(color, p, vec4(0.0));
    if (VIEW_DEPTH) imageStore(view_depth, p, vec4(0.0));
    return;
  }
  const vec4 po = imageLoad(position_object, p);
  const int object = int(po.w);
  vec3 c = vec3(0.0);
  float depth = pc.far_depth;
  if (object >= 0) {
    const vec4 nd = imageLoad(normal_depth, p);
    c = blinn_phong(frame.objects[object], po.xyz, nd.xyz);
    depth = nd.w;
  }
  imageStore(color, p, vec4(c, 1.0));
  if (VIEW_DEPTH) imageStore(view_depth, p, vec4(depth));
}
