// Names of passes, inputs and resources, as the graph file, --set, --input and --output write them.
//
// The tools address them as PASS.PARAM and NAME=FILE, and the compiler derives names of its own from them:
// PASS.NAME for a pass's scratch images, histories and unnamed outputs, and NAME:WHAT for the resources and passes
// it inserts itself. So a name is 1 to kMaxNameLength letters, digits, '_' and '-': it can never collide with a
// derived name, and every name can be addressed and printed as it is.
#pragma once

#include <string>
#include <string_view>

#include "core/diagnostics.hpp"

namespace vrg::graph {

// Empty when `name` is valid, otherwise why not, to follow "WHAT 'NAME' ": "contains '.', which ...".
std::string name_problem(std::string_view name);

// Reports an invalid name at `loc`; `what` is "pass name", "resource name", "input name" or "output name".
// Returns whether the name is valid.
bool check_name(const std::string& name, const SourceLoc& loc, const std::string& what, Diagnostics& diag);

}  // namespace vrg::graph
