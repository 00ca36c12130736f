// Reads a graph file (schema version 1, docs/design.md) into a GraphDesc, reporting every structural problem at its
// line and column. Meaning (pass types, parameters, formats) is checked by the compiler.
#pragma once

#include <string>

#include "core/diagnostics.hpp"
#include "graph/graph_desc.hpp"

namespace vrg::graph {

inline constexpr int kSchemaVersion = 1;

GraphDesc load_graph_file(const std::string& path, Diagnostics& diag);
GraphDesc parse_graph(const std::string& text, const std::string& file, Diagnostics& diag);

// Parses a size as written in a graph (`[w, h]`, `display`, `{like: R, scale: S}`).
std::optional<SizeExpr> parse_size(const YAML::Node& node, const std::string& file, Diagnostics& diag);

}  // namespace vrg::graph
