// `--set pass.param=value`, `--set display.key=value`, `--set scene.key=value` (docs/design.md, command-line contract).
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "graph/graph_desc.hpp"

namespace vrg::graph {

// Applies each override to the graph as if it had been written in the file; problems are reported against
// the pseudo-file "--set TEXT". Parameter values are checked later, by the compiler, against the schema.
void apply_overrides(GraphDesc& graph, const std::vector<std::string>& sets, Diagnostics& diag);

}  // namespace vrg::graph
