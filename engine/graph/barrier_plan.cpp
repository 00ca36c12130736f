// Barriers and layout transitions (synchronization2), planned once per graph; pass code never writes one.
//
// State is tracked per memory (a transient block, or an external image), because images that share a block must
// be ordered against each other; layouts are tracked per image. A transient image's first use in a frame discards
// (old layout UNDEFINED) after waiting for whatever last touched its block. Frames repeat, so the plan is the steady
// state: the frame is simulated once to find the state it ends in, then planned again starting from that state.
//
// Images that share a block differ in size, and an image barrier covers its own image only: the part of a block
// beyond a smaller image was last touched by some larger one, which that smaller image's barrier does not name. So
// a transient image's discarding transition waits for every stage that touches its block in a frame (and every
// write), not only for the last user: each aliased image's first barrier then orders it directly after all
// others, which the synchronization validation layer checks per image.
#include <map>

#include "graph/compiler_internal.hpp"

namespace vrg::graph::detail {
namespace {

struct MemoryState {
  unsigned write_stages = 0, write_access = 0;  // the last write
  unsigned read_stages = 0;                     // reads since that write
  unsigned visible_stages = 0, visible_access = 0;  // where that write has been made visible
};

struct Tracker {
  const Plan& plan;
  std::map<int, MemoryState> memory;  // key: block index, or -1 - resource index for external images
  std::vector<Layout> layout;
  std::map<int, std::pair<unsigned, unsigned>> block_touch;  // block -> every stage and write access in a frame

  explicit Tracker(const Plan& p) : plan(p), layout(p.resources.size(), Layout::undefined) {
    for (const PlannedStep& s : p.steps)
      for (const StepResourceUse& u : s.uses) {
        const int block = p.resources[size_t(u.resource)].block;
        if (block < 0) continue;
        const UseInfo info = use_info(u.use);
        block_touch[block].first |= info.stages;
        block_touch[block].second |= info.writes;
      }
  }

  int memory_key(int r) const { return plan.resources[r].block >= 0 ? plan.resources[r].block : -1 - r; }

  // Returns whether `use` of resource r needs a barrier, and fills it.
  bool access(int r, Use use, bool discard, Barrier& out) {
    MemoryState& m = memory[memory_key(r)];
    const UseInfo info = use_info(use);
    const bool writes = info.writes != 0;
    const bool same_layout = layout[r] == info.layout && !discard;
    const bool visible = (m.visible_stages & info.stages) == info.stages &&
                         (m.visible_access & info.reads) == info.reads;
    out = Barrier{r, discard ? Layout::undefined : layout[r], info.layout, 0, 0, info.stages, info.reads | info.writes};
    bool needed;
    if (writes || !same_layout) {
      // A write, or a layout transition (which writes), waits for the last write and every read since.
      out.src_stages = m.write_stages | m.read_stages;
      out.src_access = m.write_access;
      const int block = plan.resources[size_t(r)].block;
      if (discard && block >= 0) {  // and an aliased image for every other user of its block (above)
        out.src_stages |= block_touch[block].first;
        out.src_access |= block_touch[block].second;
      }
      needed = true;
    } else {
      // A read in the same layout waits only for a write it cannot see yet.
      needed = m.write_stages != 0 && !visible;
      out.src_stages = m.write_stages;
      out.src_access = m.write_access;
    }
    if (writes) {
      m = MemoryState{info.stages, info.writes, 0, 0, 0};
    } else {
      m.read_stages |= info.stages;
      if (needed) {
        m.visible_stages |= info.stages;
        m.visible_access |= info.reads;
      }
      if (!same_layout) m.write_stages |= info.stages;  // later readers must wait for the transition too
    }
    layout[r] = info.layout;
    return needed;
  }
};

// An imported image arrives anew each frame in the caller's layout, after the caller's semaphore: its first use
// waits in its own stage (where the semaphore wait is), from the arrival layout.
void arrive_imports(Plan& plan, Tracker& t) {
  for (PlannedImport& imp : plan.imports) {
    const PlannedResource& r = plan.resources[size_t(imp.resource)];
    t.layout[size_t(imp.resource)] = imp.desc.arrive;
    unsigned stages = 0;
    for (const StepResourceUse& u : plan.steps[size_t(r.first_step)].uses)
      if (u.resource == imp.resource) stages |= use_info(u.use).stages;
    imp.arrival_stages = stages;
    t.memory[t.memory_key(imp.resource)] = MemoryState{stages, access_none, 0, 0, 0};
  }
}

void simulate_frame(Plan& plan, Tracker& t, bool record) {
  arrive_imports(plan, t);
  for (int s = 0; s < int(plan.steps.size()); ++s) {
    PlannedStep& step = plan.steps[s];
    if (record) step.barriers.clear();
    for (const StepResourceUse& u : step.uses) {
      const PlannedResource& r = plan.resources[u.resource];
      // A history keeps its content from the previous frame, an imported image arriving in a defined layout keeps
      // the caller's; everything else written first in a frame is new.
      bool keeps = r.kind == ResourceKind::input || r.kind == ResourceKind::history;
      for (const PlannedImport& imp : plan.imports)
        if (imp.resource == u.resource && imp.desc.arrive != Layout::undefined) keeps = true;
      const bool discard = !keeps && r.first_step == s && use_writes(u.use);
      Barrier b;
      if (t.access(u.resource, u.use, discard, b) && record) step.barriers.push_back(b);
    }
  }
  // Outputs copied out at the end of every frame are part of the frame: the next frame's first use waits for it.
  if (record) plan.frame_readback_barriers.clear();
  if (plan.readback_every_frame)
    for (const std::string& name : plan.outputs) {
      const int r = plan.find_resource(name);
      if (r < 0 || plan.resources[size_t(r)].kind == ResourceKind::imported) continue;
      Barrier b;
      if (t.access(r, Use::transfer_read, false, b) && record) plan.frame_readback_barriers.push_back(b);
    }
  // Imported images leave each frame in the layout the caller takes them in (presentation, for a swapchain),
  // made available to whatever comes next: the caller's own work, or the next frame, which may write the same image
  // (a direct import) while this one is still in flight.
  if (record) plan.frame_end_barriers.clear();
  for (const PlannedImport& imp : plan.imports) {
    const MemoryState& m = t.memory[t.memory_key(imp.resource)];
    const Layout from = t.layout[size_t(imp.resource)];
    if (record && (from != imp.desc.leave || m.write_stages))
      plan.frame_end_barriers.push_back({imp.resource, from, imp.desc.leave, m.write_stages | m.read_stages,
                                         m.write_access, stage_all, access_memory});
  }
}

}  // namespace

void plan_barriers(Plan& plan) {
  Tracker t(plan);
  // Inputs start as the upload left them.
  for (int r = 0; r < int(plan.resources.size()); ++r)
    if (plan.resources[r].kind == ResourceKind::input) {
      Barrier ignored;
      t.access(r, Use::transfer_write, true, ignored);
    }
  simulate_frame(plan, t, false);
  // Steady state: every frame starts as the previous one ended.
  const Tracker end_of_frame = t;
  simulate_frame(plan, t, true);
  // Setup: from the upload into the state a frame starts in.
  for (int r = 0; r < int(plan.resources.size()); ++r) {
    if (plan.resources[r].kind != ResourceKind::input || plan.resources[r].first_step < 0) continue;
    plan.upload_barriers.push_back(
        {r, Layout::undefined, Layout::transfer_dst, stage_none, access_none, stage_copy, access_transfer_write});
    const MemoryState& m = end_of_frame.memory.at(-1 - r);
    Barrier b{r, Layout::transfer_dst, end_of_frame.layout[r], stage_copy, access_transfer_write,
              m.visible_stages ? m.visible_stages : m.read_stages, m.visible_access};
    plan.setup_barriers.push_back(b);
  }
  // Histories: once, from UNDEFINED into the layout a frame leaves them in (their content starts undefined).
  for (int r = 0; r < int(plan.resources.size()); ++r) {
    if (plan.resources[r].kind != ResourceKind::history || plan.resources[r].first_step < 0) continue;
    const MemoryState& m = end_of_frame.memory.at(-1 - r);
    plan.setup_barriers.push_back({r, Layout::undefined, end_of_frame.layout[r], stage_none, access_none,
                                   m.write_stages | m.read_stages, m.write_access | m.visible_access});
  }
  // Readback: outputs to the copy source layout after the last frame.
  for (const std::string& name : plan.outputs) {
    const int r = plan.find_resource(name);
    if (r < 0 || plan.resources[size_t(r)].kind == ResourceKind::imported) continue;
    Barrier b;
    if (t.access(r, Use::transfer_read, false, b)) plan.readback_barriers.push_back(b);
  }
}

}  // namespace vrg::graph::detail
