// Rotational reprojection folded into the distortion (docs/hmdview.md): a sample position in an eye's rendered
// image, in that image's pixels, moved to where the display-time view direction lies in the render-time image.
// The rotation R_r^-1 · R_d and each eye's rendered-image frustum (tan-angle bounds) come from
// engine/optics/head_pose.hpp through passes/distort/timewarp.cpp, one slot of a uniform ring per frame.
layout(constant_id = 5) const bool TIMEWARP = false;
layout(set = 0, binding = TIMEWARP_BINDING, std140) uniform Timewarp {
  mat3 rotation;         // display-time eye frame to render-time eye frame
  vec4 tan_bounds[2];    // per eye: left, right, bottom, top of its rendered image, over the near distance
} tw;

// q: pixels of eye `eye`'s rendered image of `size`; outside (-1, -1) when the direction points behind the eye.
vec2 timewarp(vec2 q, int eye, vec2 size) {
  if (!TIMEWARP) return q;
  const vec4 b = tw.tan_bounds[eye];
  const vec3 v = tw.rotation * vec3(mix(b.x, b.y, q.x / size.x), mix(b.w, b.z, q.y / size.y), -1.0);
  if (v.z >= 0.0) return vec2(-1.0);
  const vec2 t = v.xy / -v.z;
  return vec2((t.x - b.x) / (b.y - b.x) * size.x, (b.w - t.y) / (b.w - b.z) * size.y);
}
