// Shared by the depth-of-field shaders (REFERENCE.md section 6): linear depth from the depth slot, and the circle
// of confusion in pixels. The numbers come from engine/optics (dof.cpp, depth.cpp) through push constants.
layout(set = 0, binding = 0) uniform sampler2D depth_tex;  // d32 depth buffer or r32f linear depth (mm)

layout(push_constant) uniform DofPush {
  vec4 frustum;        // left, right, bottom, top at the near plane (for Euclidean distance)
  float near_mm, far_mm;
  int mapping;         // 0 reversed, 1 standard, 2 reversed_infinite, 3 linear (r32f, mm)
  int euclidean;       // 1: distance along the pixel's ray, 0: axial depth
  float pupil_mm;
  float inv_focus;     // 1/d_f (0: focus at infinity); used when focus_px.x < 0
  float px_per_radian; // 0.5·screen/pitch: the CoC radius in pixels is A·|1/z − 1/d_f| times this
  float max_radius_px;
  ivec2 focus_px;      // >= 0: focus on the depth under this pixel (the gaze point)
  int taps;            // 0: every pixel of the disc; N: a golden-angle spiral of N taps
  int tile_px;         // pixels per near_tiles texel at this resolution (16, or 8 at half resolution)
} pc;

// Closed forms of optics/depth.cpp; NaN, Inf, depth 0 (reversed: infinitely far) all come out as +inf = far.
float linear_depth(float d) {
  const float n = pc.near_mm, f = pc.far_mm;
  float z;
  if (pc.mapping == 3) z = d;
  else if (pc.mapping == 0) z = n * f / (n + d * (f - n));
  else if (pc.mapping == 1) z = n * f / (f - d * (f - n));
  else z = n / d;
  return (isnan(z) || z <= 0.0) ? 1.0 / 0.0 : z;
}

float distance_at(ivec2 p, ivec2 size) {
  const float z = linear_depth(texelFetch(depth_tex, p, 0).r);
  if (pc.euclidean == 0 || isinf(z)) return z;
  const vec2 uv = (vec2(p) + 0.5) / vec2(size);
  const float x = mix(pc.frustum.x, pc.frustum.y, uv.x) / pc.near_mm;
  const float y = mix(pc.frustum.w, pc.frustum.z, uv.y) / pc.near_mm;
  return z * sqrt(1.0 + x * x + y * y);
}

// 1/d_f: the focus_mm given, or the distance under the gaze pixel (full-resolution coordinates, whatever the
// resolution of the shader's own image: `unused_size` is kept for the callers' symmetry).
// 1/d_f for this frame: the focus_mm given, or the distance under the gaze pixel (full-resolution coordinates).
float target_inverse_focus() {
  if (pc.focus_px.x < 0) return pc.inv_focus;
  const ivec2 size = textureSize(depth_tex, 0);
  const float z = distance_at(clamp(pc.focus_px, ivec2(0), size - 1), size);
  return isinf(z) ? 0.0 : 1.0 / z;
}

#ifdef FOCUS_BINDING
// The focus the frame uses, after temporal smoothing (dof_focus.comp writes it into a 1x1 history image).
layout(set = 0, binding = FOCUS_BINDING, r32f) uniform readonly image2D focus_image;
float inverse_focus(ivec2 unused_size) { return imageLoad(focus_image, ivec2(0)).r; }
#endif

// Radius in pixels of the blur disc of a point at distance z (0.5·A·|1/z − 1/d_f|·screen/p), capped.
float coc_px(float z, float inv_focus) {
  const float inv_z = isinf(z) ? 0.0 : 1.0 / z;
  return min(pc.max_radius_px, pc.pupil_mm * abs(inv_z - inv_focus) * pc.px_per_radian);
}
