#version 460
#extension GL_GOOGLE_include_directive : require
#include "scene.glsl"
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 world_position;
layout(location = 1) out vec3 world_normal;
layout(location = 2) out vec3 gouraud_color;
layout(location = 3) out float view_depth;
// A depth prepass draws with this shader alone (DEPTH_ONLY) before the shading pass tests for equal depth, so both
// must place every vertex identically. `precise` forbids the compiler to contract or reorder the position's
// arithmetic, which it might do differently in the two variants (docs/shading.md). (`invariant gl_Position` says
// the same but decorates a block member, which this SPIR-V validator rejects.)
layout(constant_id = 1) const bool DEPTH_ONLY = false;

void main() {
  const ObjectData o = frame.objects[pc.object];
  precise vec4 position = o.mvp * vec4(in_position, 1.0);
  gl_Position = position;
  if (DEPTH_ONLY) return;
  const vec4 wp = o.model * vec4(in_position, 1.0);
  world_position = wp.xyz;
  world_normal = normalize(mat3(o.normal_matrix) * in_normal);
  // Axial view depth: affine over each triangle in 3D, so perspective-correct interpolation reproduces it exactly.
  view_depth = -(frame.view * wp).z;
  gouraud_color = SHADING == 1 ? blinn_phong(o, world_position, world_normal) : vec3(0.0);
}
