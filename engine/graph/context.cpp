#include "graph/context.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/program_path.hpp"
#include "graph/compiler.hpp"
#include "graph/loader.hpp"
#include "graph/overrides.hpp"
#include "optics/display.hpp"
#include "optics/profile.hpp"
#include "scene/scene.hpp"

namespace vrg::graph {

std::vector<std::string> default_config_dirs() {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  // Kept even when missing, so a mistyped $VRGRAPH_CONFIG_DIR shows up in "no profiles found under ...".
  if (const char* env = std::getenv("VRGRAPH_CONFIG_DIR"); env && *env) dirs.emplace_back(env);
  const fs::path here = program_folder();
  std::vector<fs::path> candidates;
  if (!here.empty()) {
    candidates.push_back(here / VRGRAPH_EXE_TO_CONFIG_DIR);  // an installed tool: PREFIX/bin/../share/vrgraph/configs
    if (path_is_within(here, VRGRAPH_BUILD_DIR)) candidates.emplace_back(VRGRAPH_CONFIG_DIR);  // this build tree
  }
  candidates.emplace_back(VRGRAPH_INSTALLED_CONFIG_DIR);  // the prefix it was configured for
  for (const fs::path& c : candidates) {
    std::error_code ec;
    const std::string d = c.lexically_normal().string();
    if (fs::is_directory(c, ec) && std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
  }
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
    options.display_failed = !profile;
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
    else
      options.scene_failed = true;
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
