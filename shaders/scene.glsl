// The raster pass's per-frame uniforms and the Blinn-Phong model (docs/shading.md), shared by the vertex
// shader (Gouraud) and the fragment shader (Phong, flat). The layout matches passes/raster/frame_uniforms.hpp.
#define MAX_OBJECTS 16
#define MAX_LIGHTS 4

struct ObjectData {
  mat4 mvp;            // projection · eye view · model, computed in double on the CPU
  mat4 model;          // object to world
  mat4 normal_matrix;  // inverse transpose of the model's upper 3x3
  vec4 ambient;        // k_a
  vec4 diffuse;        // k_d
  vec4 specular;       // k_s, w: shininess s
  vec4 emission;       // k_e
};

layout(set = 0, binding = 0, std140) uniform Frame {
  mat4 view;                             // world to this eye's view space
  vec4 eye_world;                        // this eye's position
  vec4 ambient_light;                    // I_a
  vec4 light_position[MAX_LIGHTS];
  vec4 light_color[MAX_LIGHTS];          // I_light
  vec4 light_attenuation[MAX_LIGHTS];    // k_c, k_l, k_q
  ivec4 counts;                          // x: lights, y: procedural texture octaves (shading cost)
  ObjectData objects[MAX_OBJECTS];
} frame;

#ifndef SCENE_OWN_PUSH
layout(push_constant) uniform Push { int object; } pc;
#endif

layout(constant_id = 0) const int SHADING = 0;  // 0 phong, 1 gouraud, 2 flat

// Value noise on the integer lattice with a PCG hash, smoothly interpolated: one octave of a procedural texture.
float lattice(ivec3 p) {
  uint v = uint(p.x) * 73856093u ^ uint(p.y) * 19349663u ^ uint(p.z) * 83492791u;
  v = v * 747796405u + 2891336453u;
  v = ((v >> ((v >> 28u) + 4u)) ^ v) * 277803737u;
  return float((v >> 22u) ^ v) / 4294967295.0;
}

float value_noise(vec3 x) {
  const ivec3 i = ivec3(floor(x));
  const vec3 f = x - floor(x);
  const vec3 u = f * f * (3.0 - 2.0 * f);
  float n = 0.0;
  for (int k = 0; k < 8; ++k) {
    const ivec3 o = ivec3(k & 1, (k >> 1) & 1, k >> 2);
    const vec3 w = mix(1.0 - u, u, vec3(o));
    n += w.x * w.y * w.z * lattice(i + o);
  }
  return n;
}

// `octaves` octaves of fractal noise in [0, 1] at world position p (mm): the shading-cost knob.
float procedural_texture(vec3 p, int octaves) {
  float sum = 0.0, amplitude = 0.5, norm = 0.0;
  vec3 q = p / 8.0;
  for (int i = 0; i < octaves; ++i) {
    sum += amplitude * value_noise(q);
    norm += amplitude;
    amplitude *= 0.5;
    q = mod(q * 2.03, 4096.0);  // stays finite at any octave count (the lattice hash repeats every 4096 cells)
  }
  return norm > 0.0 ? sum / norm : 1.0;
}

// I = k_e + k_a·I_a + Σ att(dist)·(k_d·max(0, N·L) + k_s·max(0, N·H)^s)·I_light, H = normalize(L + V),
// att = 1/(k_c + k_l·dist + k_q·dist²). Two-sided: a normal facing away from the viewer is flipped, because the
// teapot's inside shows through its openings.
vec3 blinn_phong(ObjectData o, vec3 p, vec3 n) {
  if (frame.counts.y > 0) {  // the texture darkens the diffuse and ambient color by up to half
    const float t = 0.5 + 0.5 * procedural_texture(p, frame.counts.y);
    o.diffuse.rgb *= t;
    o.ambient.rgb *= t;
  }
  const vec3 v = normalize(frame.eye_world.xyz - p);
  if (dot(n, v) < 0.0) n = -n;
  vec3 c = o.emission.rgb + o.ambient.rgb * frame.ambient_light.rgb;
  for (int i = 0; i < frame.counts.x; ++i) {
    const vec3 to_light = frame.light_position[i].xyz - p;
    const float dist = length(to_light);
    const vec3 l = to_light / dist;
    const vec3 h = normalize(l + v);
    const vec3 k = frame.light_attenuation[i].xyz;
    const float att = 1.0 / (k.x + k.y * dist + k.z * dist * dist);
    const vec3 diffuse = o.diffuse.rgb * max(0.0, dot(n, l));
    const vec3 specular = o.specular.rgb * pow(max(0.0, dot(n, h)), o.specular.w);
    c += att * (diffuse + specular) * frame.light_color[i].rgb;
  }
  return c;
}
