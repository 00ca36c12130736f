// Shared by the distort shaders (docs/distortion.md): the warp's numbers from engine/optics/distortion.cpp
// (passes/distort: DistortPush), and g(r) of the model.
layout(push_constant) uniform Push {
  vec4 k;                 // polynomial k1..k4, or panotools a, b, c, d
  vec4 channel_scale;     // s_R, s_G, s_B
  vec4 to_image_left;     // xy: the rendered field's origin in viewport pixels; zw: rendered pixels per viewport pixel
  vec4 to_image_right;
  vec2 centre_left_px;    // lens centre in each eye's viewport, pixels from its top-left corner
  vec2 centre_right_px;
  vec2 viewport_px;       // one eye's viewport on the panel
  float px_to_r;          // panel pixels to the model's normalised radius (pitch / radius scale)
  int model;              // 0 none, 1 polynomial, 2 panotools
#ifdef DISTORT_LUT_BUILD
  int n;                  // LUT grid points per side
#endif
} pc;

// g(r), r in the model's normalised units.
float warp_factor(float r) {
  if (pc.model == 1) {
    const float r2 = r * r;
    return 1.0 + r2 * (pc.k.x + r2 * (pc.k.y + r2 * (pc.k.z + r2 * pc.k.w)));
  }
  if (pc.model == 2) return ((pc.k.x * r + pc.k.y) * r + pc.k.z) * r + pc.k.w;
  return 1.0;
}
