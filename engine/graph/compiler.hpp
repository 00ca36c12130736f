// The graph compiler: validation (all errors at once), culling, order, shapes, lifetimes, aliasing, barriers.
#pragma once

#include <optional>

#include "core/diagnostics.hpp"
#include "graph/graph_desc.hpp"
#include "graph/pass_schema.hpp"
#include "graph/plan.hpp"

namespace vrg::graph {

// Returns the plan, or nothing when `diag` has errors (every one found is reported).
std::optional<Plan> compile_graph(const GraphDesc& graph, const PassRegistry& registry, const CompileOptions& options,
                                  Diagnostics& diag);

}  // namespace vrg::graph
