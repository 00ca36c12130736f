#include "graph/overrides.hpp"

#include <map>

#include "core/spelling.hpp"
#include "core/yaml_util.hpp"

namespace vrg::graph {

void apply_overrides(GraphDesc& graph, const std::vector<std::string>& sets, Diagnostics& diag) {
  std::map<std::string, std::string> first_set;  // TARGET.KEY -> the --set that gave it
  for (const std::string& text : sets) {
    const SourceLoc loc{"--set " + text, 0, 0};
    const size_t eq = text.find('=');
    const size_t dot = text.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
      diag.error(loc, "expected --set PASS.PARAM=VALUE, display.KEY=VALUE or scene.KEY=VALUE");
      continue;
    }
    const std::string target = text.substr(0, dot);
    const std::string key = text.substr(dot + 1, eq - dot - 1);
    // Two values for one key would leave the last one silently winning.
    if (auto [it, fresh] = first_set.emplace(text.substr(0, eq), text); !fresh) {
      diag.error(loc, "'" + it->first + "' is set twice: by --set " + it->second + " and by --set " + text);
      continue;
    }
    const int errors_before = diag.error_count();
    const YAML::Node value = parse_yaml_value(text.substr(eq + 1), loc, diag);
    if (diag.error_count() > errors_before) continue;
    if (target == "display") {
      graph.display_overrides.push_back({key, value, loc});
      continue;
    }
    if (target == "scene") {
      graph.scene_overrides.push_back({key, value, loc});
      continue;
    }
    PassDesc* pass = nullptr;
    std::vector<std::string> names{"display", "scene"};
    for (PassDesc& p : graph.passes) {
      names.push_back(p.name);
      if (p.name == target) pass = &p;
    }
    if (!pass) {
      diag.error(loc, "the graph has no pass named '" + target + "'" + did_you_mean(target, names));
      continue;
    }
    bool replaced = false;
    for (ParamEntry& e : pass->params)
      if (e.name == key) {
        e.value = value;
        e.value_loc = loc;
        replaced = true;
      }
    if (!replaced) pass->params.push_back({key, loc, value, loc});
  }
}

}  // namespace vrg::graph
