// Cycles, culling and order (docs/design.md: passes that feed no output are culled; order is stable).
#include <algorithm>
#include <functional>
#include <queue>

#include "core/text.hpp"
#include "graph/compiler_internal.hpp"
#include "graph/pass_schema.hpp"

namespace vrg::graph::detail {
namespace {

// Pass i depends on pass j when i reads a resource j writes.
std::vector<std::vector<int>> dependencies(const Build& b) {
  std::vector<std::vector<int>> deps(b.passes.size());
  for (size_t i = 0; i < b.passes.size(); ++i)
    for (const auto& [slot, res] : b.passes[i].in)
      if (auto it = b.producer_of.find(res); it != b.producer_of.end())
        if (std::find(deps[i].begin(), deps[i].end(), it->second) == deps[i].end()) deps[i].push_back(it->second);
  return deps;
}

}  // namespace

bool check_cycles(Build& b) {
  const auto deps = dependencies(b);
  enum Color { white, grey, black };
  std::vector<Color> color(b.passes.size(), white);
  std::vector<int> stack;
  bool ok = true;
  // Depth-first along "reads from"; a grey node met again closes a cycle, reported once with its path.
  std::function<void(int)> visit = [&](int i) {
    color[i] = grey;
    stack.push_back(i);
    for (int j : deps[i]) {
      if (color[j] == grey) {
        // The stack runs from j to i, each entry read by the one before it; data flows j -> i -> ... -> j.
        std::vector<std::string> path{b.passes[j].desc->name};
        for (auto it = stack.rbegin(); *it != j; ++it) path.push_back(b.passes[*it].desc->name);
        path.push_back(b.passes[j].desc->name);
        b.diag.error(b.passes[j].desc->loc, "cycle in the graph: " + join(path, " -> "));
        ok = false;
      } else if (color[j] == white) {
        visit(j);
      }
    }
    stack.pop_back();
    color[i] = black;
  };
  for (size_t i = 0; i < b.passes.size(); ++i)
    if (color[i] == white) visit(int(i));
  return ok;
}

void cull_and_order(Build& b) {
  const auto deps = dependencies(b);
  const size_t n = b.passes.size();
  // Roots: passes that write a graph output, and passes run for their side effects.
  std::vector<bool> kept(n, false);
  std::vector<int> work;
  for (size_t i = 0; i < n; ++i) {
    bool root = b.passes[i].type->schema.side_effect;
    for (const auto& [slot, res] : b.passes[i].out) root = root || b.outputs.count(res);
    if (root) {
      kept[i] = true;
      work.push_back(int(i));
    }
  }
  while (!work.empty()) {
    const int i = work.back();
    work.pop_back();
    for (int j : deps[i])
      if (!kept[j]) {
        kept[j] = true;
        work.push_back(j);
      }
  }
  for (size_t i = 0; i < n; ++i) {
    if (kept[i]) continue;
    const ResolvedPass& p = b.passes[i];
    std::vector<std::string> readers, written;
    for (const auto& [slot, res] : p.out) {
      written.push_back("'" + res + "'");
      for (size_t j = 0; j < n; ++j)
        for (const auto& [s2, r2] : b.passes[j].in)
          if (r2 == res) readers.push_back("'" + b.passes[j].desc->name + "'");
    }
    std::sort(readers.begin(), readers.end());
    readers.erase(std::unique(readers.begin(), readers.end()), readers.end());
    const std::string reason =
        readers.empty() ? "nothing reads what it writes (" + join(written, ", ") + ") and none of it is a graph output"
                        : "what it writes feeds only culled passes (" + join(readers, ", ") + ")";
    b.plan.culled.push_back({p.desc->name, p.desc->type, p.desc->loc, reason});
  }
  // Kahn's algorithm; among ready passes the one first in the file runs first (stable order).
  std::vector<int> pending(n, 0);
  std::vector<std::vector<int>> dependents(n);
  for (size_t i = 0; i < n; ++i)
    if (kept[i])
      for (int j : deps[i]) {
        ++pending[i];
        dependents[j].push_back(int(i));
      }
  auto later = [&](int a, int c) { return b.passes[a].desc->file_order > b.passes[c].desc->file_order; };
  std::priority_queue<int, std::vector<int>, decltype(later)> ready(later);
  for (size_t i = 0; i < n; ++i)
    if (kept[i] && pending[i] == 0) ready.push(int(i));
  while (!ready.empty()) {
    const int i = ready.top();
    ready.pop();
    b.order.push_back(i);
    for (int d : dependents[i])
      if (--pending[d] == 0) ready.push(d);
  }
}

}  // namespace vrg::graph::detail
