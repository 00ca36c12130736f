// Built-in scenes (REFERENCE.md §8).
#include <functional>
#include <utility>

#include "core/spelling.hpp"
#include "scene/scene.hpp"

namespace vrg::scene {
namespace {

// EE267's teapot material (REFERENCE.md §8): white, ambient 0.3, diffuse 1, specular 1, shininess 120.
Material ee267_material() { return {glm::dvec3(0.3), glm::dvec3(1), glm::dvec3(1), 120.0}; }

Object teapot_at(const glm::dvec3& position_mm) {
  Object o;
  o.position = position_mm;
  o.material = ee267_material();
  return o;
}

// EE267's demo scene, numbers from REFERENCE.md §8.
Scene ee267() {
  Scene s;
  s.preset = "ee267";
  for (const glm::dvec3& p : {glm::dvec3(-70, 10, 0), glm::dvec3(0, -30, 100), glm::dvec3(70, -10, -130),
                              glm::dvec3(0, 60, -200)})
    s.objects.push_back(teapot_at(p));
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
  s.objects.push_back(teapot_at(glm::dvec3(0)));
  s.lights.push_back(PointLight{glm::dvec3(100, 100, 200)});
  s.ambient_light = glm::dvec3(1);
  s.camera = Camera{glm::dvec3(2.15, 15.75, 90), glm::dvec3(2.15, 15.75, 0), glm::dvec3(0, 1, 0), 10.0, 1000.0};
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
