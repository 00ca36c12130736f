// Shared by the depth-of-field shaders (docs/dof.md): inverse distance from the depth slot, and the
// circle of confusion in pixels. The numbers come from engine/optics (dof.cpp, depth.cpp) through push constants.
//
// The depth slot is a d32 depth buffer or an r32f linear depth (mm) at binding 0, or with LAYERED_DEPTH the r32f
// view depth layers of a foveated_raster pass (docs/foveation.md, "Reading the layers") from binding LAYER_BINDING
// (the includer's: after its own; binding 0 then holds a layer so that it has an image), each
// pixel's depth being the set's sample at its centre, which is the composited view depth's pixel bit for bit
// outside the blend bands. A shader that reads no depth defines DOF_NO_DEPTH.
#if defined(LAYERED_DEPTH)
#include "layer_reader.glsl"
float depth_at(ivec2 p) { return layered_sample(vec2(p) + 0.5).r; }
ivec2 depth_size() { return LAYERS_IMAGE; }
#elif !defined(DOF_NO_DEPTH)
layout(set = 0, binding = 0) uniform sampler2D depth_tex;
float depth_at(ivec2 p) { return texelFetch(depth_tex, p, 0).r; }
ivec2 depth_size() { return textureSize(depth_tex, 0); }
#endif
// Everything fixed for a pipeline is a specialization constant, not a push constant: lavapipe evaluates a branch on
// a push constant even when no lane takes it (the Euclidean branch cost the tiles step 4 ms at 1080p), and reads a
// push constant again for every 8 pixels, which the gather paid on every tap (docs/platform.md). The numbers come
// from engine/optics (dof.cpp, depth.cpp) through passes/dof.
layout(constant_id = 1) const bool LINEAR_DEPTH = false;  // an r32f linear depth in mm: 1/z = 1/d
layout(constant_id = 2) const bool EUCLIDEAN = false;     // distance along the pixel's ray, not axial depth
layout(constant_id = 10) const float TAN_LEFT = -1.0;     // the frustum over the near distance (Euclidean distance)
layout(constant_id = 11) const float TAN_RIGHT = 1.0;
layout(constant_id = 12) const float TAN_BOTTOM = -1.0;
layout(constant_id = 13) const float TAN_TOP = 1.0;
layout(constant_id = 14) const float INV_SCALE = 1.0;  // 1/z = INV_SCALE·d + INV_OFFSET for a d32 buffer
layout(constant_id = 15) const float INV_OFFSET = 0.0;  // (optics::inverse_depth)
layout(constant_id = 16) const float PUPIL_MM = 4.0;
layout(constant_id = 17) const float FIXED_INV_FOCUS = 0.0;  // 1/d_f of focus_mm (0: infinity), when there is no focus pixel
layout(constant_id = 18) const float PX_PER_RADIAN = 1.0;  // 0.5·screen/pitch: the CoC radius in pixels is A·|1/z − 1/d_f| times this
layout(constant_id = 19) const float MAX_RADIUS_PX = 11.0;

// Everything here works in inverse distance (mm⁻¹): the circle of confusion is A·|1/z − 1/d_f| in angle, 1/z is
// one fma of a d32 depth in every mapping, and infinity is 0. NaN, Inf, depth 0 or below (reversed: infinitely
// far) all come out as 0 = far.
float inverse_depth(float d) {
  float inv;
  if (LINEAR_DEPTH) {
    inv = 1.0 / d;
  } else {
    inv = fma(d, INV_SCALE, INV_OFFSET);
  }
  return (inv > 0.0 && !isinf(inv)) ? inv : 0.0;
}

#ifndef DOF_NO_DEPTH
// 1/distance of pixel p: axial, or along the pixel's ray (z·sqrt(1 + x² + y²) in tan-angle x, y).
float inverse_distance_at(ivec2 p, ivec2 size) {
  float scale = 1.0;
  if (EUCLIDEAN) {
    const vec2 uv = (vec2(p) + 0.5) / vec2(size);
    // mix(left, right, uv.x), written out and precise: with constant ends the compiler would lower mix differently.
    precise const float x = TAN_LEFT * (1.0 - uv.x) + TAN_RIGHT * uv.x;
    precise const float y = TAN_TOP * (1.0 - uv.y) + TAN_BOTTOM * uv.y;
    scale = inversesqrt(1.0 + x * x + y * y);
  }
  return inverse_depth(depth_at(p)) * scale;
}

// 1/d_f for this frame: the focus_mm given (focus_px.x < 0), or the distance under the gaze pixel focus_px
// (full-resolution coordinates).
float target_inverse_focus(ivec2 focus_px) {
  if (focus_px.x < 0) return FIXED_INV_FOCUS;
  const ivec2 size = depth_size();
  return inverse_distance_at(clamp(focus_px, ivec2(0), size - 1), size);
}
#endif

#ifdef FOCUS_BINDING
// The focus the frame uses, after temporal smoothing (dof_focus.comp writes it into a 1x1 history image).
layout(set = 0, binding = FOCUS_BINDING, r32f) uniform readonly image2D focus_image;
float inverse_focus() { return imageLoad(focus_image, ivec2(0)).r; }
#endif

// Radius in pixels of the blur disc of a point at inverse distance inv_z (0.5·A·|1/z − 1/d_f|·screen/p), capped.
// `precise` keeps the order written: with constants the compiler would reassociate the product and round differently.
float coc_px(float inv_z, float inv_focus) {
  precise const float c = PUPIL_MM * abs(inv_z - inv_focus) * PX_PER_RADIAN;
  return min(MAX_RADIUS_PX, c);
}
