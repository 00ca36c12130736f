// Shared by the distort shaders (docs/distortion.md): the warp's numbers from engine/optics/distortion.cpp
// (passes/distort: warp_spec), and g(r) of the model. They are specialization constants, fixed for a pipeline:
// lavapipe reads a push constant again for every 8 pixels (docs/platform.md).
layout(constant_id = 10) const float K0 = 0.0;  // polynomial k1..k4, or panotools a, b, c, d
layout(constant_id = 11) const float K1 = 0.0;
layout(constant_id = 12) const float K2 = 0.0;
layout(constant_id = 13) const float K3 = 0.0;
layout(constant_id = 14) const float SCALE_R = 1.0;  // s_R, s_G, s_B
layout(constant_id = 15) const float SCALE_G = 1.0;
layout(constant_id = 16) const float SCALE_B = 1.0;
layout(constant_id = 17) const float PX_TO_R = 1.0;  // panel pixels to the model's normalised radius
layout(constant_id = 18) const int MODEL = 0;        // 0 none, 1 polynomial, 2 panotools
layout(constant_id = 19) const float VIEWPORT_W = 1.0;  // one eye's viewport on the panel
layout(constant_id = 20) const float VIEWPORT_H = 1.0;
// Per eye: the rendered field's origin in viewport pixels and rendered pixels per viewport pixel, and the lens
// centre in the eye's viewport, pixels from its top-left corner.
layout(constant_id = 21) const float TO_IMAGE_LEFT_X = 0.0;
layout(constant_id = 22) const float TO_IMAGE_LEFT_Y = 0.0;
layout(constant_id = 23) const float TO_IMAGE_LEFT_SX = 1.0;
layout(constant_id = 24) const float TO_IMAGE_LEFT_SY = 1.0;
layout(constant_id = 25) const float TO_IMAGE_RIGHT_X = 0.0;
layout(constant_id = 26) const float TO_IMAGE_RIGHT_Y = 0.0;
layout(constant_id = 27) const float TO_IMAGE_RIGHT_SX = 1.0;
layout(constant_id = 28) const float TO_IMAGE_RIGHT_SY = 1.0;
layout(constant_id = 29) const float CENTRE_LEFT_X = 0.0;
layout(constant_id = 30) const float CENTRE_LEFT_Y = 0.0;
layout(constant_id = 31) const float CENTRE_RIGHT_X = 0.0;
layout(constant_id = 32) const float CENTRE_RIGHT_Y = 0.0;

const vec4 WARP_K = vec4(K0, K1, K2, K3);
const vec3 CHANNEL_SCALE = vec3(SCALE_R, SCALE_G, SCALE_B);
const vec2 VIEWPORT_PX = vec2(VIEWPORT_W, VIEWPORT_H);
vec2 centre_px(int eye) { return eye == 1 ? vec2(CENTRE_RIGHT_X, CENTRE_RIGHT_Y) : vec2(CENTRE_LEFT_X, CENTRE_LEFT_Y); }
vec4 to_image(int eye) {
  return eye == 1 ? vec4(TO_IMAGE_RIGHT_X, TO_IMAGE_RIGHT_Y, TO_IMAGE_RIGHT_SX, TO_IMAGE_RIGHT_SY)
                  : vec4(TO_IMAGE_LEFT_X, TO_IMAGE_LEFT_Y, TO_IMAGE_LEFT_SX, TO_IMAGE_LEFT_SY);
}

// g(r), r in the model's normalised units.
float warp_factor(float r) {
  if (MODEL == 1) {
    const float r2 = r * r;
    return 1.0 + r2 * (WARP_K.x + r2 * (WARP_K.y + r2 * (WARP_K.z + r2 * WARP_K.w)));
  }
  if (MODEL == 2) return ((WARP_K.x * r + WARP_K.y) * r + WARP_K.z) * r + WARP_K.w;
  return 1.0;
}
