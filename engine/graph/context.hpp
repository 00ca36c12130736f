// What a graph needs besides its passes: the display profile (`display:`, defaulting to desktop_1080p_600mm when a
// raster pass needs one) and the scene (`scene:`), with their `--set display.K=V` / `--set scene.K=V` overrides.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "graph/graph_desc.hpp"
#include "graph/pass_schema.hpp"
#include "graph/plan.hpp"

namespace vrg::graph {

inline constexpr const char* kDefaultDisplay = "desktop_1080p_600mm";

// The folders searched for profiles, in order: $VRGRAPH_CONFIG_DIR if set; PREFIX/share/vrgraph/configs beside the
// running executable (an installed tool); the source tree's configs/ when the executable is in this build tree; the
// install prefix the build was configured with. Folders that do not exist are left out.
std::vector<std::string> default_config_dirs();

// Loads the profile and scene into compile options; every problem goes to `diag`.
CompileOptions graph_context(const GraphDesc& graph, const PassRegistry& registry,
                             const std::vector<std::string>& config_dirs, Diagnostics& diag);

// Parses, overrides, resolves the profile and scene, and compiles a graph given as YAML text (tools that make
// graphs, and tests). Every problem goes to `diag`; nothing is returned when there are errors. `adjust` may change
// the options before compiling (imports, readback every frame).
std::optional<Plan> compile_graph_text(const std::string& yaml, const std::string& name,
                                       const std::vector<std::string>& sets, const PassRegistry& registry,
                                       Diagnostics& diag, const std::map<std::string, Extent>& input_sizes = {},
                                       const std::function<void(CompileOptions&)>& adjust = {});

}  // namespace vrg::graph
