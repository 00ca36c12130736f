// Built-in scenes (docs/shading.md).
#include <functional>
#include <utility>

#include "core/spelling.hpp"
#include "scene/scene.hpp"

namespace vrg::scene {
namespace {

// EE267's teapot material (docs/shading.md): ambient 0.3, diffuse 1, specular 1, shininess 120. The ambient and
// diffuse coefficients scale a base color (white specular): with a white light, a white teapot would reach 1.3
// where it faces the light and clip to flat white in an 8-bit preview; base colors of at most 0.7 keep the lit
// side below 1 and tell the four teapots apart.
Material ee267_material(const glm::dvec3& base_color) {
  return {0.3 * base_color, 1.0 * base_color, glm::dvec3(1), 120.0};
}

Object teapot_at(const glm::dvec3& position_mm, const glm::dvec3& base_color) {
  Object o;
  o.position = position_mm;
  o.material = ee267_material(base_color);
  return o;
}

// EE267's demo scene, numbers from docs/shading.md.
Scene ee267() {
  Scene s;
  s.preset = "ee267";
  const std::pair<glm::dvec3, glm::dvec3> teapots[] = {{{-70, 10, 0}, {0.70, 0.45, 0.30}},
                                                       {{0, -30, 100}, {0.60, 0.60, 0.60}},
                                                       {{70, -10, -130}, {0.35, 0.55, 0.70}},
                                                       {{0, 60, -200}, {0.50, 0.65, 0.40}}};
  for (const auto& [position, color] : teapots) s.objects.push_back(teapot_at(position, color));
  s.lights.push_back(PointLight{glm::dvec3(100, 100, 200)});
  s.ambient_light = glm::dvec3(1);
  s.camera = Camera{glm::dvec3(0, 0, 800), glm::dvec3(0), glm::dvec3(0, 1, 0), 100.0, 100000.0};
  return s;
}

// One teapot at the origin, filling the view. At 10 mm per data unit it spans x −30..34.3, y 0..31.5,
// z −20..20 mm, so the eye looks straight down −z at the box centre (2.15, 15.75, 0) from 90 mm. A 16:9 view of
// 30° vertical field shows 2·90·tan 15° = 48.2 mm vertically and 16/9 of that, 85.7 mm, horizontally: the
// teapot's silhouette fills about 75 % of the width and, with the near half of the body bulging toward the eye,
// about 70 % of the height (scene_test measures both). Its nearest point is 70 mm away, beyond near 10.
Scene single() {
  Scene s;
  s.preset = "single";
  s.objects.push_back(teapot_at(glm::dvec3(0), glm::dvec3(0.6)));
  s.lights.push_back(PointLight{glm::dvec3(100, 100, 200)});
  s.ambient_light = glm::dvec3(1);
  s.camera = Camera{glm::dvec3(2.15, 15.75, 90), glm::dvec3(2.15, 15.75, 0), glm::dvec3(0, 1, 0), 10.0, 1000.0};
  s.backdrop_z_mm = -60;
  return s;
}

const std::vector<std::pair<std::string, std::function<Scene()>>>& presets() {
  static const std::vector<std::pair<std::string, std::function<Scene()>>> table{{"ee267", ee267},
                                                                                  {"single", single}};
  return table;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [name, make] : presets()) names.push_back(name);
  return names;
}

Scene make_preset(const std::string& name) {
  for (const auto& [preset, make] : presets())
    if (preset == name) return make();
  std::string list;
  for (const std::string& n : preset_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown scene preset '" + name + "'" + did_you_mean(name, preset_names()) + "; presets: " +
                   list);
}

}  // namespace vrg::scene
