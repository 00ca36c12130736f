#include "graph/context.hpp"

#include <cstdlib>

#include "graph/compiler.hpp"
#include "graph/loader.hpp"
#include "graph/overrides.hpp"
#include "optics/display.hpp"
#include "optics/profile.hpp"
#include "scene/scene.hpp"

namespace vrg::graph {

std::vector<std::string> default_config_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("VRGRAPH_CONFIG_DIR"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back(VRGRAPH_CONFIG_DIR);
  return dirs;
}

CompileOptions graph_context(const GraphDesc& graph, const PassRegistry& registry,
                             const std::vector<std::string>& config_dirs, Diagnostics& diag) {
  CompileOptions options;
  bool has_raster = false;
  for (const PassDesc& p : graph.passes)
    if (const PassType* t = registry.find(p.type)) has_raster |= t->schema.kind == PassKind::raster;
  std::string display;
  if (graph.display) display = graph.display->name;
  else if (has_raster || !graph.display_overrides.empty()) display = kDefaultDisplay;
  if (!display.empty()) {
    std::vector<optics::ProfileOverride> overrides;
    for (const KeyOverride& o : graph.display_overrides) overrides.push_back({o.key, o.value, o.loc});
    const SourceLoc name_loc = graph.display ? graph.display->loc : SourceLoc{graph.path, 0, 0};
    auto profile = optics::load_profile(display, config_dirs, overrides, diag, name_loc);
    if (profile) {
      options.display = optics::eye_resolution(*profile);
      options.display_profile = std::make_shared<optics::DisplayProfile>(*profile);
    }
  }
  if (graph.scene_loc.line > 0) {  // the graph has a `scene:` key
    std::vector<scene::SceneOverride> overrides;
    for (const KeyOverride& o : graph.scene_overrides) overrides.push_back({o.key, o.value, o.loc});
    if (auto s = scene::read_scene(graph.scene, graph.path, overrides, diag))
      options.scene = std::make_shared<scene::Scene>(*s);
  } else {
    for (const KeyOverride& o : graph.scene_overrides)
      diag.error(o.loc, "the graph has no 'scene:' section to override");
  }
  return options;
}

std::optional<Plan> compile_graph_text(const std::string& yaml, const std::string& name,
                                       const std::vector<std::string>& sets, const PassRegistry& registry,
                                       Diagnostics& diag, const std::map<std::string, Extent>& input_sizes,
                                       const std::function<void(CompileOptions&)>& adjust) {
  GraphDesc g = parse_graph(yaml, name, diag);
  if (diag.has_errors()) return std::nullopt;
  apply_overrides(g, sets, diag);
  CompileOptions options = graph_context(g, registry, default_config_dirs(), diag);
  options.input_sizes = input_sizes;
  if (adjust) adjust(options);
  if (diag.has_errors()) return std::nullopt;
  return compile_graph(g, registry, options, diag);
}

}  // namespace vrg::graph
