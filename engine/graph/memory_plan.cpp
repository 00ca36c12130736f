// Lifetimes and aliasing: transient images whose lifetimes (in steps) do not overlap share one memory block.
#include <algorithm>
#include <numeric>

#include "graph/compiler_internal.hpp"

namespace vrg::graph::detail {

void plan_memory(Plan& plan) {
  for (int s = 0; s < int(plan.steps.size()); ++s)
    for (const StepResourceUse& u : plan.steps[s].uses) {
      PlannedResource& r = plan.resources[u.resource];
      if (r.first_step < 0) r.first_step = s;
      r.last_step = s;
    }
  std::vector<int> transient;
  for (int i = 0; i < int(plan.resources.size()); ++i) {
    const PlannedResource& r = plan.resources[i];
    if (!r.external() && r.first_step >= 0) transient.push_back(i);
  }
  // In order of first use; among images born in the same step, the larger first so blocks are sized early.
  std::stable_sort(transient.begin(), transient.end(), [&](int a, int b) {
    const PlannedResource &ra = plan.resources[a], &rb = plan.resources[b];
    return ra.first_step != rb.first_step ? ra.first_step < rb.first_step : ra.bytes > rb.bytes;
  });
  for (int i : transient) {
    PlannedResource& r = plan.resources[i];
    plan.transient_bytes_unaliased += r.bytes;
    int best = -1;
    for (int k = 0; k < int(plan.blocks.size()); ++k) {
      const MemoryBlock& blk = plan.blocks[k];
      const bool free = std::all_of(blk.resources.begin(), blk.resources.end(),
                                    [&](int m) { return plan.resources[m].last_step < r.first_step; });
      if (!free) continue;
      if (best < 0) {
        best = k;
        continue;
      }
      // Best fit: the smallest block that holds it; failing that, the largest (it grows least).
      const uint64_t have = blk.bytes, cur = plan.blocks[best].bytes;
      const bool fits = have >= r.bytes, cur_fits = cur >= r.bytes;
      if ((fits && (!cur_fits || have < cur)) || (!fits && !cur_fits && have > cur)) best = k;
    }
    if (best < 0) {
      plan.blocks.push_back({});
      best = int(plan.blocks.size()) - 1;
    }
    MemoryBlock& blk = plan.blocks[best];
    blk.bytes = std::max(blk.bytes, r.bytes);
    blk.resources.push_back(i);
    r.block = best;
  }
  plan.transient_bytes_aliased = std::accumulate(plan.blocks.begin(), plan.blocks.end(), uint64_t(0),
                                                 [](uint64_t s, const MemoryBlock& b) { return s + b.bytes; });
}

}  // namespace vrg::graph::detail
