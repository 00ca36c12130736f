// The raster pass's uniform buffer, laid out as std140 to match shaders/scene.glsl.
#pragma once

#include <cstdint>

namespace vrg::passes {

inline constexpr int kMaxObjects = 16;
inline constexpr int kMaxLights = 4;

struct alignas(16) ObjectUniforms {
  float mvp[16];
  float model[16];
  float normal_matrix[16];
  float ambient[4];
  float diffuse[4];
  float specular[4];  // w: shininess
  float emission[4];
};

struct alignas(16) FrameUniforms {
  float view[16];
  float eye_world[4];
  float ambient_light[4];
  float light_position[kMaxLights][4];
  float light_color[kMaxLights][4];
  float light_attenuation[kMaxLights][4];
  int32_t counts[4];
  ObjectUniforms objects[kMaxObjects];
};

static_assert(sizeof(ObjectUniforms) == 256);
static_assert(sizeof(FrameUniforms) == 64 + 16 + 16 + 3 * 16 * kMaxLights + 16 + 256 * kMaxObjects);

}  // namespace vrg::passes
