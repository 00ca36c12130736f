// One row of up to 8 pixels of a coarse foveation layer upsampled, register-blocked (docs/platform.md): a window of
// UPSAMPLE_WINDOW texels of the two layer rows around the row, blended vertically once per texel, then each output
// picks its two texels with compare-and-select (a dynamic array index would spill to memory on lavapipe).
//
// The texels per pixel lie between UPSAMPLE_TEXELS_MIN and UPSAMPLE_TEXELS_MAX at any gaze (passes::upsample_row),
// so pixel k of the row takes its left texel within floor(k·min) .. floor(k·max) + 1 of the first, give or take the
// rounding of the texel positions, and the window holds what the last pixel can reach. Each pixel compares only
// those one to three candidates: comparing the whole window cost the desktop composite a tenth of its time
// (docs/platform.md).
//
// The arithmetic is layer_bilinear's (foveated_layers.glsl) and foveate_composite.comp's: the texel position
// (p - x0 + 1/2)·scale - 1/2 with one texels-per-pixel product, the clamp to the layer, vertical then horizontal
// interpolation, so any of them may produce any pixel. Used by the composite (foveate_upsample.comp), the display
// step and dof's sharp color (convert.comp).
//
// The includer defines UPSAMPLE_WINDOW, UPSAMPLE_TEXELS_MIN, UPSAMPLE_TEXELS_MAX, `vec4 row_texel(ivec2 texel)` (a
// load from the layer) and `void row_store(ivec2 pixel, vec4 value)`.

// Pixels x0 .. min(x0 + 8, x_end) - 1 of image row y, from a layer whose square is `rect` (x0, y0, x1, y1) in the
// image and whose render size is `size`.
void upsample_row(int x0, int x_end, int y, ivec4 rect, ivec2 size) {
  const vec2 scale = vec2(size) / vec2(rect.zw - rect.xy);
  const float ty = (float(y - rect.y) + 0.5) * scale.y - 0.5;
  const int iy = int(floor(ty));
  const float fy = ty - float(iy);
  const int first = int(floor((float(x0 - rect.x) + 0.5) * scale.x - 0.5));
  vec4 row[UPSAMPLE_WINDOW];
  for (int j = 0; j < UPSAMPLE_WINDOW; ++j)
    row[j] = mix(row_texel(clamp(ivec2(first + j, iy), ivec2(0), size - 1)),
                 row_texel(clamp(ivec2(first + j, iy + 1), ivec2(0), size - 1)), fy);
  // No early exit, so that the compiler can unroll the loop and fold each pixel's bounds below to constants.
  for (int k = 0; k < 8; ++k) {
    const int x = x0 + k;
    const float tx = (float(x - rect.x) + 0.5) * scale.x - 0.5;
    const int ix = int(floor(tx));
    const int i = ix - first;
    const float fx = tx - float(ix);
    // i lies in lo .. hi; 0.01 texels covers the rounding of tx and of the first texel's position (a few ulps of
    // positions below 16384). The first pixel takes the first texel: its position is the same expression.
    const int lo = k == 0 ? 0 : int(floor(float(k) * UPSAMPLE_TEXELS_MIN - 0.01));
    const int hi = k == 0 ? 0 : int(floor(float(k) * UPSAMPLE_TEXELS_MAX + 0.01)) + 1;
    // The lowest candidate is taken unless a higher one matches: one comparison fewer per pixel.
    vec4 left = row[0], right = row[1];
    for (int j = 1; j < UPSAMPLE_WINDOW - 1; ++j)
      if (j >= lo && j <= hi && (j == lo || i == j)) {
        left = row[j];
        right = row[j + 1];
      }
    if (x < x_end) row_store(ivec2(x, y), mix(left, right, fx));
  }
}
