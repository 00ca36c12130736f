// Shared by the compute shaders. Images are storage images read with imageLoad (faster than texelFetch on
// lavapipe, docs/platform.md); reads need a format qualifier, writes do not (shaderStorageImageWriteWithoutFormat).

ivec2 clamp_to_image(ivec2 p, ivec2 size) { return clamp(p, ivec2(0), size - 1); }

// How far q lies inside a foveation layer's square `rect` (x0, y0, x1, y1) of an image of `image` pixels, measured
// to its edges that are not the image's border only, which bound no blend (docs/foveation.md); 1e30 when every
// edge is on the border. The composite and the readers of a layer set blend across the band where this is below
// blend_px.
float inner_edge_distance(vec2 q, ivec4 rect, ivec2 image) {
  float d = 1e30;
  if (rect.x > 0) d = min(d, q.x - float(rect.x));
  if (rect.y > 0) d = min(d, q.y - float(rect.y));
  if (rect.z < image.x) d = min(d, float(rect.z) - q.x);
  if (rect.w < image.y) d = min(d, float(rect.w) - q.y);
  return d;
}
