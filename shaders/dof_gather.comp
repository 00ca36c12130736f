#version 460
#extension GL_GOOGLE_include_directive : require
// Gather depth of field, "scatter as gather" (docs/dof.md): a pixel takes each neighbour q at distance d
// whose own blur disc reaches it (c_q >= d, with a one-pixel soft edge), weighted by 1/(π·c_q²) so a sample spreads
// its energy over its disc. A neighbour behind the pixel is limited by the pixel's own disc (min(c_q, c_p)), so a
// sharp foreground never takes in the blurred background behind it, while a blurred foreground spreads over a
// sharp background. It is dispatched indirectly with one workgroup per tile of the list dof_dilate.comp built:
// tiles whose neighbourhood is in focus (max CoC < 0.5 px) are never visited, they keep the copy dof_tiles.comp made.
//
// The disc walks its rows from edge to edge (not its bounding square: on lavapipe a tap outside the disc costs its
// loads even though it adds nothing). With samples: spiral the pattern adapts to the tile: dof_dilate.comp lists a
// tile whose disc has no more taps than the spiral for this pipeline with SPIRAL off (the exact disc), the others
// for the one with SPIRAL on, so a pixel takes min(disc, spiral) taps, growing with the area of its circle of
// confusion up to the spiral's count, and no tile costs more than the disc would.
#include "common.glsl"
#define FOCUS_BINDING 5
#define DOF_NO_DEPTH  // the inverse distances come from the tiles or distances step
#include "dof.glsl"
#define TILE_LIST_BINDING 6
#include "dof_tiles.glsl"
// One workgroup is one tile: 16x16 pixels, or 8x8 at half resolution.
layout(constant_id = 0) const int TILE = 16;
layout(local_size_x_id = 0, local_size_y_id = 0) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D color;
layout(set = 0, binding = 1, r32f) uniform readonly image2D near_tiles;
layout(set = 0, binding = 2) uniform writeonly image2D dst;
layout(set = 0, binding = 3, r32f) uniform readonly image2D inv_distances;  // 1/distance, from the tiles step
// Spiral offsets in pixels for a unit radius (xy), precomputed on the CPU: tap i at angle 2.39996·i (the golden
// angle) and radius sqrt((i + 0.5)/N), so the taps cover the disc evenly.
layout(set = 0, binding = 4, std140) uniform Spiral { vec4 unit_offset[1024]; } spiral;

float weight(float c) { const float r = max(c, 0.5); return 1.0 / (3.14159265 * r * r); }

// The sampling pattern is a specialization constant, not a branch per tap on a push constant, which lavapipe
// would pay for on both sides (shaders/dof.glsl).
layout(constant_id = 3) const bool SPIRAL = false;
layout(constant_id = 4) const int TAPS = 0;  // spiral taps

struct Gather {
  vec4 sum;
  float total;
};

// Adds neighbour p + o to the gather when its disc reaches the pixel.
void tap(inout Gather g, ivec2 p, ivec2 o, ivec2 size, float reach, float inv0, float c0, float inv_focus) {
  if (o == ivec2(0)) return;
  const ivec2 q = p + o;
  if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) return;
  const float d = length(vec2(o));
  if (d > reach + 0.5) return;
  const float inv_q = imageLoad(inv_distances, q).r;
  const float cq = coc_px(inv_q, inv_focus);
  const float reach_q = inv_q < inv0 ? min(cq, c0) : cq;  // q behind the pixel: limited by the pixel's disc
  const float coverage = clamp(reach_q - d + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) return;
  const float w = coverage * weight(cq);
  g.sum += imageLoad(color, q) * w;
  g.total += w;
}

// The last x of row y inside the disc of tap(): length(vec2(x, y)) <= reach + 0.5 (-1: the row is empty). The float
// estimate is off by at most one, so it is settled with tap()'s own test.
int row_half_width(int y, float reach) {
  const float edge = reach + 0.5;
  int w = int(sqrt(max(edge * edge - float(y * y), 0.0)));
  if (length(vec2(w + 1, y)) <= edge) ++w;
  if (length(vec2(w, y)) > edge) --w;
  return w;
}

vec4 gather(ivec2 p, ivec2 size, float reach, vec4 centre) {
  const float inv_focus = inverse_focus();
  const float inv0 = imageLoad(inv_distances, p).r;
  const float c0 = coc_px(inv0, inv_focus);
  Gather g = Gather(centre * weight(c0), weight(c0));
  if (SPIRAL) {
    for (int i = 0; i < TAPS; ++i) tap(g, p, ivec2(round(spiral.unit_offset[i].xy * reach)), size, reach, inv0, c0, inv_focus);
  } else {
    const int r = int(ceil(reach));
    for (int y = -r; y <= r; ++y) {  // every pixel of the disc, row by row
      const int w = min(row_half_width(y, reach), r);
      for (int x = -w; x <= w; ++x) tap(g, p, ivec2(x, y), size, reach, inv0, c0, inv_focus);
    }
  }
  return g.sum / g.total;
}

void main() {
  const ivec2 size = imageSize(dst);
  // The disc's tiles are list 0, the spiral's list 2 (shaders/dof_tiles.glsl).
  const ivec2 t = workgroup_tile(SPIRAL ? 2u * list_words(imageSize(near_tiles)) : 0u);
  if (t.x < 0) return;  // a group of the last row past the end of the list
  const ivec2 p = t * TILE + ivec2(gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(p, size))) return;
  // Tiles hold full-resolution radii; at half resolution (TILE 8) a radius is half as many pixels.
  const float reach = imageLoad(near_tiles, t).r * (float(TILE) / 16.0);
  imageStore(dst, p, gather(p, size, reach, imageLoad(color, p)));
}
