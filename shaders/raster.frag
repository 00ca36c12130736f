#version 460
#extension GL_GOOGLE_include_directive : require
#include "scene.glsl"
layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;
layout(location = 2) in vec3 gouraud_color;
layout(location = 3) in float view_depth;
layout(location = 0) out vec4 out_color;
layout(location = 1) out float out_view_depth;

void main() {
  const ObjectData o = frame.objects[pc.object];
  vec3 c;
  if (SHADING == 1) {
    c = gouraud_color;
  } else {
    // Flat: the triangle's own normal, from the screen-space derivatives of the world position.
    const vec3 n = SHADING == 2 ? normalize(cross(dFdx(world_position), dFdy(world_position))) : normalize(world_normal);
    c = blinn_phong(o, world_position, n);
  }
  out_color = vec4(c, 1.0);
  out_view_depth = view_depth;
}
