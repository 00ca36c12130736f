// A graph file as written: names, values and where each came from. The loader fills it (structure and key checks);
// the compiler gives it meaning (pass types, slots, parameters, formats, sizes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"
#include "core/format.hpp"

namespace vrg::graph {

// A resource size as written: `[w, h]`, `display`, or `{like: R, scale: S}` / `scale: [sx, sy]`.
struct SizeExpr {
  enum class Kind { fixed, display, like } kind = Kind::fixed;
  Extent fixed{};
  std::string like;
  double scale_x = 1.0, scale_y = 1.0;
  SourceLoc loc;
};
std::string size_expr_string(const SizeExpr& s);

// What an input binds from its EXR file.
enum class InputChannels { rgba, z };

struct InputDesc {
  std::string name;
  SourceLoc loc;
  InputChannels channels = InputChannels::rgba;
  std::optional<Format> format;  // default: rgba16f for rgba, r32f for z
  std::optional<Extent> size;    // optional; checked against the bound file
};

struct ResourceDesc {
  std::string name;
  SourceLoc loc;
  std::optional<Format> format;
  SourceLoc format_loc;
  std::optional<SizeExpr> size;
};

struct SlotBinding {
  std::string slot;
  SourceLoc slot_loc;
  std::string resource;
  SourceLoc resource_loc;
};

struct ParamEntry {
  std::string name;
  SourceLoc name_loc;
  YAML::Node value;
  SourceLoc value_loc;
};

struct PassDesc {
  std::string name;
  SourceLoc loc;  // of the list item
  std::string type;
  SourceLoc type_loc;
  std::vector<SlotBinding> in, out;
  std::vector<ParamEntry> params;
  int file_order = 0;
};

struct NamedRef {
  std::string name;
  SourceLoc loc;
};

// `--set display.KEY=V` / `--set scene.KEY=V`: kept for the profile and scene readers.
struct KeyOverride {
  std::string key;
  YAML::Node value;
  SourceLoc loc;
};

struct GraphDesc {
  std::string path;
  int version = 0;
  std::optional<NamedRef> display;
  YAML::Node scene;  // kept as written; the scene module validates it
  SourceLoc scene_loc;
  std::vector<InputDesc> inputs;
  std::vector<ResourceDesc> resources;
  std::vector<PassDesc> passes;
  std::vector<NamedRef> outputs;
  std::vector<KeyOverride> display_overrides, scene_overrides;
};

}  // namespace vrg::graph
