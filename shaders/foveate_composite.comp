#version 460
#extension GL_GOOGLE_include_directive : require
// One layer of the foveation composite (docs/foveation.md), dispatched over that layer's square: the layers
// are composited from the outermost (over the whole image) inward, each inner layer blended over what the outer
// ones wrote, across a band of blend_px inside its edges (edges on the image border are not boundaries). A layer
// with one texel per display pixel is read exactly, so the fovea passes through unchanged; coarser layers are
// upsampled bilinearly from four imageLoads (on lavapipe a filtered texture fetch in a compute shader costs about
// 70 ns per pixel, four loads about a quarter of that).
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, IN_FORMAT) uniform readonly image2D layer;
#ifndef DST_FORMAT
#define DST_FORMAT rgba16f  // the composited color; r32f for foveated_raster's view depth
#endif
layout(set = 0, binding = 1, DST_FORMAT) uniform image2D dst;
// Fixed for a pipeline, so that lavapipe does not pay for the paths a dispatch does not take (docs/platform.md):
// read `layer` one texel per pixel at the pixel itself (a full-size fovea), and blend over what is there
// across the band (an inner layer's band; its interior and the outermost layer are written).
layout(constant_id = 0) const bool EXACT = false;
layout(constant_id = 1) const bool BLEND = false;
layout(constant_id = 9) const int AREA_COUNT = 4;  // the rectangles a dispatch covers: 1, or up to 4
#include "area_groups.glsl"
layout(push_constant) uniform Push {
  ivec4 areas[4];  // the parts of the square this dispatch covers, their first workgroups and workgroups per row
  ivec4 first;     // (shaders/area_groups.glsl)
  ivec4 columns;
  ivec4 rect;      // x0, y0, x1, y1 of the layer's square in display pixels
  ivec2 size;      // the layer's render size this frame: the image is allocated for any gaze and may be larger
  float blend_px;  // BLEND: the band's width
} pc;

void main() {
  const ivec2 display = imageSize(dst);
  ivec4 area;
  ivec2 origin;
  if (!area_group(pc.areas, pc.first, pc.columns, ivec2(3), area, origin)) return;
  const ivec2 p = origin + ivec2(gl_LocalInvocationID.xy);
  if (any(greaterThanEqual(p, area.zw))) return;
  const ivec2 size = pc.size;
  const ivec2 extent = pc.rect.zw - pc.rect.xy;
  vec4 c;
  if (EXACT) {
    c = imageLoad(layer, p);
  } else if (size == extent) {
    c = imageLoad(layer, p - pc.rect.xy);
  } else {
    // Texels per pixel once, then a product per pixel: the blocked upsample and the layer readers compute the
    // same (shaders/foveate_upsample.comp, foveated_layers.glsl), so any of them may produce any pixel.
    const vec2 scale = vec2(size) / vec2(extent);
    const vec2 t = (vec2(p - pc.rect.xy) + 0.5) * scale - 0.5;
    const ivec2 i = ivec2(floor(t));
    const vec2 f = t - vec2(i);
    const vec4 a = imageLoad(layer, clamp_to_image(i, size));
    const vec4 b = imageLoad(layer, clamp_to_image(i + ivec2(1, 0), size));
    const vec4 d = imageLoad(layer, clamp_to_image(i + ivec2(0, 1), size));
    const vec4 e = imageLoad(layer, clamp_to_image(i + ivec2(1, 1), size));
    c = mix(mix(a, d, f.y), mix(b, e, f.y), f.x);  // vertical first, as the blocked upsample does
  }
  if (BLEND) {
    const float d = inner_edge_distance(vec2(p) + 0.5, pc.rect, display);
    if (d < pc.blend_px) c = mix(imageLoad(dst, p), c, smoothstep(0.0, pc.blend_px, d));
  }
  imageStore(dst, p, c);
}
