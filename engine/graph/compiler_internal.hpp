// State shared by the compiler's stages (compiler.cpp, schedule.cpp, shapes.cpp, memory_plan.cpp, barrier_plan.cpp).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "graph/compiler.hpp"

namespace vrg::graph::detail {

struct ResolvedPass {
  const PassDesc* desc = nullptr;
  const PassType* type = nullptr;
  ParamSet params;
  std::map<std::string, std::string> in, out;  // slot -> resource name
  std::map<std::string, SourceLoc> in_loc, out_loc;
};

struct Build {
  Build(const GraphDesc& g, const PassRegistry& r, const CompileOptions& o, Diagnostics& d)
      : graph(g), registry(r), options(o), diag(d) {}
  const GraphDesc& graph;
  const PassRegistry& registry;
  const CompileOptions& options;
  Diagnostics& diag;

  std::vector<ResolvedPass> passes;          // in file order, only passes of a known type
  std::map<std::string, int> producer_of;    // resource -> index into passes
  std::map<std::string, const InputDesc*> inputs;
  std::set<std::string> outputs;
  std::set<std::string> unresolved_outputs;  // written by passes of an unknown type
  std::vector<int> order;                    // kept passes in execution order (indices into passes)
  Plan plan;
};

void resolve_passes(Build& b);     // types, parameters, slots, producers, readers, outputs
bool check_cycles(Build& b);       // false when a cycle was reported
void cull_and_order(Build& b);     // culled passes with reasons; stable topological order
void shape_resources(Build& b);    // formats, sizes, scratch images, steps
void plan_imports(Build& b);       // outputs written into the caller's images; conversion passes inserted
void plan_memory(Plan& plan);      // lifetimes, aliasing into blocks
void plan_barriers(Plan& plan);    // per-step barriers, setup and readback barriers

}  // namespace vrg::graph::detail
