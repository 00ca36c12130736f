#version 460
#extension GL_GOOGLE_include_directive : require
#include "scene.glsl"
layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;
layout(location = 2) in vec3 gouraud_color;
layout(location = 3) in float view_depth;
// DEFERRED: write the shading inputs instead of shading (the G-buffer of shaders/raster_shade.comp, which then
// shades each visible pixel exactly once): location 0 the world position and the object, location 1 the normal
// and the view depth. Otherwise location 0 is the color and location 1 the view depth.
layout(constant_id = 2) const bool DEFERRED = false;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_aux;

void main() {
  if (DEFERRED) {
    const vec3 n = SHADING == 2 ? normalize(cross(dFdx(world_position), dFdy(world_position))) : normalize(world_normal);
    out_color = vec4(world_position, float(pc.object));
    out_aux = vec4(n, view_depth);
    return;
  }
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
  out_aux = vec4(view_depth, 0.0, 0.0, 0.0);
}
