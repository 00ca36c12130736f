#version 460
#extension GL_GOOGLE_include_directive : require
// Built-in test images, in linear values: checkerboard, grid (for distortion), gradient, Siemens star, white noise.
#include "common.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform writeonly image2D dst;
layout(push_constant) uniform Push {
  int kind;        // 0 checkerboard, 1 grid, 2 gradient, 3 siemens star, 4 noise
  int cell_px;     // checkerboard cell and grid spacing
  int line_px;     // grid line width
  int spokes;      // Siemens star spoke pairs
  uint seed;       // noise
} pc;

// PCG hash (O'Neill's permuted congruential generator step): a well-mixed 32-bit value per input.
uint pcg(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

void main() {
  const ivec2 size = imageSize(dst);
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= size.x || p.y >= size.y) return;
  vec4 c = vec4(0.0, 0.0, 0.0, 1.0);
  if (pc.kind == 0) {
    const int parity = ((p.x / pc.cell_px) + (p.y / pc.cell_px)) & 1;
    c.rgb = vec3(parity == 0 ? 1.0 : 0.0);
  } else if (pc.kind == 1) {
    // Lines are centred on multiples of cell_px, including both image edges' nearest multiples.
    const ivec2 m = p % pc.cell_px;
    const bool on = any(lessThan(m, ivec2(pc.line_px))) ;
    c.rgb = vec3(on ? 1.0 : 0.0);
  } else if (pc.kind == 2) {
    // Red across, green down, blue along the diagonal; pixel centres map to [0, 1].
    const vec2 t = size.x > 1 && size.y > 1 ? vec2(p) / vec2(size - 1) : vec2(0.0);
    c.rgb = vec3(t.x, t.y, 0.5 * (t.x + t.y));
  } else if (pc.kind == 3) {
    const vec2 d = vec2(p) + 0.5 - 0.5 * vec2(size);
    const float angle = atan(d.y, d.x);
    c.rgb = vec3(sin(float(pc.spokes) * angle) >= 0.0 ? 1.0 : 0.0);
  } else {
    const uint i = uint(p.y) * uint(size.x) + uint(p.x);
    const uint base = pcg(i ^ pcg(pc.seed));
    c = vec4(float(pcg(base) >> 8) , float(pcg(base + 1u) >> 8), float(pcg(base + 2u) >> 8), 16777215.0) / 16777215.0;
    c.a = 1.0;
  }
  imageStore(dst, p, c);
}
