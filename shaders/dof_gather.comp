#version 460
#extension GL_GOOGLE_include_directive : require
// Gather depth of field, "scatter as gather" (REFERENCE.md section 6): a pixel takes each neighbour q at distance d
// whose own blur disc reaches it (c_q >= d, with a one-pixel soft edge), weighted by 1/(π·c_q²) so a sample spreads
// its energy over its disc. A neighbour behind the pixel is limited by the pixel's own disc (min(c_q, c_p)), so a
// sharp foreground never takes in the blurred background behind it, while a blurred foreground spreads over a
// sharp background. Tiles whose neighbourhood is in focus (max CoC < 0.5 px) are copied.
#include "common.glsl"
#define FOCUS_BINDING 6
#include "dof.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1, IN_FORMAT) uniform readonly image2D color;
layout(set = 0, binding = 2, r32f) uniform readonly image2D near_tiles;
layout(set = 0, binding = 3) uniform writeonly image2D dst;
layout(set = 0, binding = 4, r32f) uniform readonly image2D distances;  // from the tiles step
// Spiral offsets in pixels for a unit radius (xy), precomputed on the CPU: tap i at angle 2.39996·i (the golden
// angle) and radius sqrt((i + 0.5)/N), so the taps cover the disc evenly.
layout(set = 0, binding = 5, std140) uniform Spiral { vec4 unit_offset[1024]; } spiral;

float weight(float c) { const float r = max(c, 0.5); return 1.0 / (3.14159265 * r * r); }

vec4 gather(ivec2 p, ivec2 size, float reach, vec4 centre) {
  const float inv_focus = inverse_focus(size);
  const float z0 = imageLoad(distances, p).r;
  const float c0 = coc_px(z0, inv_focus);
  vec4 sum = centre * weight(c0);
  float total = weight(c0);
  const int r = int(ceil(reach));
  const int count = pc.taps > 0 ? pc.taps : (2 * r + 1) * (2 * r + 1);
  for (int i = 0; i < count; ++i) {
    ivec2 o;
    if (pc.taps > 0) {
      o = ivec2(round(spiral.unit_offset[i].xy * reach));
    } else {
      o = ivec2(i % (2 * r + 1), i / (2 * r + 1)) - r;
    }
    if (o == ivec2(0)) continue;
    const ivec2 q = p + o;
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    const float d = length(vec2(o));
    if (d > reach + 0.5) continue;
    const float zq = imageLoad(distances, q).r;
    const float cq = coc_px(zq, inv_focus);
    const float reach_q = zq > z0 ? min(cq, c0) : cq;
    const float coverage = clamp(reach_q - d + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) continue;
    const float w = coverage * weight(cq);
    sum += imageLoad(color, q) * w;
    total += w;
  }
  return sum / total;
}

void main() {
  const ivec2 size = imageSize(dst);
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, size))) return;
  // Tiles hold full-resolution radii; at half resolution (tile_px 8) a radius is half as many pixels.
  const float reach = imageLoad(near_tiles, p / pc.tile_px).r * (float(pc.tile_px) / 16.0);
  const vec4 centre = imageLoad(color, p);
  // An if/else rather than an early return: lavapipe skips a branch no lane takes, but runs code after a partial
  // return with its lanes masked off.
  if (reach < 0.5) {
    imageStore(dst, p, centre);
  } else {
    imageStore(dst, p, gather(p, size, reach, centre));
  }
}
