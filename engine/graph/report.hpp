// What `vrgraph check` prints: the schedule, culled passes and why, resources with lifetimes and memory blocks,
// peak transient memory with and without aliasing, and the barriers. As text, or as one JSON document whose keys
// docs/check-json.md documents.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "graph/plan.hpp"

namespace vrg::graph {

std::string plan_text(const Plan& plan);
nlohmann::json plan_json(const Plan& plan);

}  // namespace vrg::graph
