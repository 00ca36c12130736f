// The graph's `scene:` mapping (docs/shading.md for what a preset holds). Table-driven: one entry per key, so a
// key is either known everywhere or nowhere, and every problem is reported before giving up.
#include <algorithm>
#include <functional>
#include <map>

#include "core/spelling.hpp"
#include "core/yaml_util.hpp"
#include "scene/scene.hpp"

namespace vrg::scene {
namespace {

// A key's value as it will be used: from the file, or from a --set that replaced it.
struct Value {
  YAML::Node node;
  std::string file;  // for loc_of: the graph file, or the "--set ..." pseudo-file
};

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

const std::vector<std::string> keys{"preset", "shading", "tessellation", "spin", "frame_time_s", "shading_cost", "backdrop"};

void read_shading(const Value& v, Scene& s, Diagnostics& diag) {
  const std::vector<std::string> names{"phong", "gouraud", "flat"};
  const auto name = as_string(v.node, v.file, "scene shading", diag);
  if (!name) return;
  for (size_t i = 0; i < names.size(); ++i)
    if (*name == names[i]) {
      s.shading = Shading(i);  // the enum's order is the table's
      return;
    }
  diag.error(loc_of(v.node, v.file),
             "unknown shading '" + *name + "'" + did_you_mean(*name, names) + "; expected one of: " + join(names));
}

void read_tessellation(const Value& v, Scene& s, Diagnostics& diag) {
  if (v.node.IsScalar() && v.node.Scalar() == "auto") {
    s.tessellation_auto = true;
    return;
  }
  Diagnostics quiet;  // our own message says what is allowed
  const auto level = as_integer(v.node, v.file, "scene tessellation", quiet);
  if (!level || *level < 1 || *level > 64) {
    const std::string got = v.node.IsScalar() ? "'" + v.node.Scalar() + "'" : yaml_kind(v.node);
    diag.error(loc_of(v.node, v.file), "scene tessellation must be a whole number from 1 to 64 or 'auto', got " + got);
    return;
  }
  s.tessellation = int(*level);
  s.tessellation_auto = false;
}

void read_spin(const Value& v, Scene& s, Diagnostics& diag) {
  if (const auto spin = as_number(v.node, v.file, "scene spin (degrees per second)", diag))
    for (Object& o : s.objects) o.spin_deg_per_s = *spin;
}

void read_frame_time(const Value& v, Scene& s, Diagnostics& diag) {
  const auto t = as_number(v.node, v.file, "scene frame_time_s", diag);
  if (!t) return;
  if (*t <= 0) {
    diag.error(loc_of(v.node, v.file), "scene frame_time_s must be positive, got '" + v.node.Scalar() + "'");
    return;
  }
  s.frame_time_s = *t;
}

void read_shading_cost(const Value& v, Scene& s, Diagnostics& diag) {
  const auto n = as_integer(v.node, v.file, "scene shading_cost (procedural texture octaves)", diag);
  if (!n) return;
  if (*n < 0 || *n > 1024) {
    diag.error(loc_of(v.node, v.file), "scene shading_cost must be 0..1024 octaves, got " + std::to_string(*n));
    return;
  }
  s.shading_cost = int(*n);
}

void read_backdrop(const Value& v, Scene& s, Diagnostics& diag) {
  if (!v.node.IsScalar() || (v.node.Scalar() != "true" && v.node.Scalar() != "false")) {
    diag.error(loc_of(v.node, v.file), "scene backdrop must be true or false");
    return;
  }
  if (v.node.Scalar() == "false") return;
  Object b;
  b.shape = Shape::backdrop;
  b.position = glm::dvec3(0, 0, s.backdrop_z_mm);
  // Ambient 0.3 and diffuse 1 of a mid-gray base, as the teapots (presets.cpp), with a dull specular.
  b.material = {glm::dvec3(0.3 * 0.5), glm::dvec3(0.5), glm::dvec3(0.2), 20.0};
  s.objects.push_back(b);
}

// The file's values, then the overrides on top; unknown keys reported with a did-you-mean.
std::map<std::string, Value> gather(const YAML::Node& node, const std::string& file,
                                    const std::vector<SceneOverride>& overrides, Diagnostics& diag) {
  std::map<std::string, Value> values;
  if (node.IsMap()) {
    check_keys(node, keys, file, "scene", diag);
    for (const auto& kv : node) values.try_emplace(kv.first.Scalar(), Value{kv.second, file});
  }
  for (const SceneOverride& o : overrides) {
    if (std::find(keys.begin(), keys.end(), o.key) == keys.end()) {
      diag.error(o.loc, "unknown scene key '" + o.key + "'" + did_you_mean(o.key, keys) +
                            "; expected one of: " + join(keys));
      continue;
    }
    values[o.key] = Value{o.value, o.loc.file};
  }
  return values;
}

}  // namespace

std::optional<Scene> read_scene(const YAML::Node& node, const std::string& file,
                                const std::vector<SceneOverride>& overrides, Diagnostics& diag) {
  const int errors_before = diag.error_count();
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
    diag.error(loc_of(node, file), "scene must be a mapping with a 'preset', got " + yaml_kind(node));
    return std::nullopt;
  }
  const std::map<std::string, Value> values = gather(node, file, overrides, diag);
  Scene scene = make_preset(preset_names().front());  // stands in until the preset is known, so the rest is checked
  const auto preset = values.find("preset");
  if (preset == values.end()) {
    diag.error(loc_of(node, file), "scene has no 'preset'; presets: " + join(preset_names()));
  } else if (const auto name = as_string(preset->second.node, preset->second.file, "scene preset", diag)) {
    try {
      scene = make_preset(*name);
    } catch (const InputError& e) {
      diag.error(loc_of(preset->second.node, preset->second.file), e.what());
    }
  }
  const std::vector<std::pair<std::string, std::function<void(const Value&, Scene&, Diagnostics&)>>> readers{
      {"shading", read_shading}, {"tessellation", read_tessellation}, {"spin", read_spin},
      {"frame_time_s", read_frame_time}, {"shading_cost", read_shading_cost}, {"backdrop", read_backdrop}};
  for (const auto& [key, read] : readers)
    if (const auto it = values.find(key); it != values.end()) read(it->second, scene, diag);
  if (diag.error_count() > errors_before) return std::nullopt;
  return scene;
}

}  // namespace vrg::scene
