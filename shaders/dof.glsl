// Shared by the depth-of-field shaders (docs/dof.md): inverse distance from the depth slot, and the
// circle of confusion in pixels. The numbers come from engine/optics (dof.cpp, depth.cpp) through push constants.
layout(set = 0, binding = 0) uniform sampler2D depth_tex;  // d32 depth buffer or r32f linear depth (mm)
// Specialization constants, not push constants: lavapipe evaluates a branch on a push constant even when no lane
// takes it (the Euclidean branch cost the tiles step 4 ms at 1080p), while a constant removes the dead code.
layout(constant_id = 1) const bool LINEAR_DEPTH = false;  // an r32f linear depth in mm: 1/z = 1/d
layout(constant_id = 2) const bool EUCLIDEAN = false;     // distance along the pixel's ray, not axial depth

layout(push_constant) uniform DofPush {
  vec4 tan_frustum;    // left, right, bottom, top over the near distance (for Euclidean distance)
  float inv_scale, inv_offset;  // 1/z = inv_scale·d + inv_offset for a d32 buffer (optics::inverse_depth)
  float pupil_mm;
  float inv_focus;     // 1/d_f (0: focus at infinity); used when focus_px.x < 0
  float px_per_radian; // 0.5·screen/pitch: the CoC radius in pixels is A·|1/z − 1/d_f| times this
  float max_radius_px;
  ivec2 unused;        // (the focus pixel is per frame: dof_focus.comp's Frame block)
  int taps;            // 0: every pixel of the disc; N: a golden-angle spiral of N taps
} pc;

// Everything here works in inverse distance (mm⁻¹): the circle of confusion is A·|1/z − 1/d_f| in angle, 1/z is
// one fma of a d32 depth in every mapping, and infinity is 0. NaN, Inf, depth 0 or below (reversed: infinitely
// far) all come out as 0 = far.
float inverse_depth(float d) {
  float inv;
  if (LINEAR_DEPTH) {
    inv = 1.0 / d;
  } else {
    inv = fma(d, pc.inv_scale, pc.inv_offset);
  }
  return (inv > 0.0 && !isinf(inv)) ? inv : 0.0;
}

// 1/distance of pixel p: axial, or along the pixel's ray (z·sqrt(1 + x² + y²) in tan-angle x, y).
float inverse_distance_at(ivec2 p, ivec2 size) {
  float scale = 1.0;
  if (EUCLIDEAN) {
    const vec2 uv = (vec2(p) + 0.5) / vec2(size);
    const float x = mix(pc.tan_frustum.x, pc.tan_frustum.y, uv.x);
    const float y = mix(pc.tan_frustum.w, pc.tan_frustum.z, uv.y);
    scale = inversesqrt(1.0 + x * x + y * y);
  }
  return inverse_depth(texelFetch(depth_tex, p, 0).r) * scale;
}

// 1/d_f for this frame: the focus_mm given (focus_px.x < 0), or the distance under the gaze pixel focus_px
// (full-resolution coordinates).
float target_inverse_focus(ivec2 focus_px) {
  if (focus_px.x < 0) return pc.inv_focus;
  const ivec2 size = textureSize(depth_tex, 0);
  return inverse_distance_at(clamp(focus_px, ivec2(0), size - 1), size);
}

#ifdef FOCUS_BINDING
// The focus the frame uses, after temporal smoothing (dof_focus.comp writes it into a 1x1 history image).
layout(set = 0, binding = FOCUS_BINDING, r32f) uniform readonly image2D focus_image;
float inverse_focus() { return imageLoad(focus_image, ivec2(0)).r; }
#endif

// Radius in pixels of the blur disc of a point at inverse distance inv_z (0.5·A·|1/z − 1/d_f|·screen/p), capped.
float coc_px(float inv_z, float inv_focus) {
  return min(pc.max_radius_px, pc.pupil_mm * abs(inv_z - inv_focus) * pc.px_per_radian);
}
