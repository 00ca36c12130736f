#version 460
#extension GL_GOOGLE_include_directive : require
// A coarse foveation layer upsampled over up to four rectangles of the image (docs/foveation.md): each invocation
// writes a row of BLOCK pixels (shaders/upsample_row.glsl). The composite dispatches it once over the parts of a
// square that it writes without blending (passes/foveated_raster/composite.cpp).
#include "common.glsl"
#define BLOCK 8
layout(local_size_x = 8, local_size_y = 8) in;
layout(constant_id = 0) const int WINDOW = 4;  // the texels the row reaches (passes::upsample_row)
layout(constant_id = 1) const float TEXELS_MIN = 0.0;  // the texels per pixel's bounds at any gaze
layout(constant_id = 2) const float TEXELS_MAX = 1.0;
layout(constant_id = 9) const int AREA_COUNT = 4;  // the rectangles a dispatch covers: 1, or up to 4
#include "area_groups.glsl"
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D layer;
layout(set = 0, binding = 1) uniform writeonly image2D dst;
layout(push_constant) uniform Push {
  ivec4 areas[4];  // the rectangles this dispatch writes (x0, y0, x1, y1), their first workgroups and workgroups
  ivec4 first;     // per row (shaders/area_groups.glsl)
  ivec4 columns;
  ivec4 rect;      // the layer's square in display pixels
  ivec2 size;      // the layer's render size this frame (its image may be larger)
} pc;

#define UPSAMPLE_WINDOW WINDOW
#define UPSAMPLE_TEXELS_MIN TEXELS_MIN
#define UPSAMPLE_TEXELS_MAX TEXELS_MAX
vec4 row_texel(ivec2 p) { return imageLoad(layer, p); }
void row_store(ivec2 p, vec4 v) { imageStore(dst, p, v); }
#include "upsample_row.glsl"

void main() {
  ivec4 area;
  ivec2 origin;
  // A workgroup covers 8 rows of 8 invocations of BLOCK pixels: 64x8.
  if (!area_group(pc.areas, pc.first, pc.columns, ivec2(6, 3), area, origin)) return;
  const int x0 = origin.x + int(gl_LocalInvocationID.x) * BLOCK;
  const int y = origin.y + int(gl_LocalInvocationID.y);
  if (x0 >= area.z || y >= area.w) return;
  upsample_row(x0, area.z, y, pc.rect, pc.size);
}
