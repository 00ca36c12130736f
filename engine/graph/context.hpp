// What a graph needs besides its passes: the display profile (`display:`, defaulting to desktop_1080p_600mm when a
// raster pass needs one) and the scene (`scene:`), with their `--set display.K=V` / `--set scene.K=V` overrides.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "graph/graph_desc.hpp"
#include "graph/pass_schema.hpp"
#include "graph/plan.hpp"

namespace vrg::graph {

inline constexpr const char* kDefaultDisplay = "desktop_1080p_600mm";

// The folders searched for profiles: $VRGRAPH_CONFIG_DIR if set, then the source tree's configs/.
std::vector<std::string> default_config_dirs();

// Loads the profile and scene into compile options; every problem goes to `diag`.
CompileOptions graph_context(const GraphDesc& graph, const PassRegistry& registry,
                             const std::vector<std::string>& config_dirs, Diagnostics& diag);

}  // namespace vrg::graph
