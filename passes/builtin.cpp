#include "passes/builtin.hpp"

namespace vrg::passes {

const graph::PassRegistry& builtin_registry() {
  static const graph::PassRegistry registry = [] {
    graph::PassRegistry r;
    r.add(pattern_pass());
    r.add(gaussian_pass());
    r.add(convert_pass());
    r.add(copy_pass());
    r.add(anaglyph_pass());
    r.add(raster_pass());
    r.add(foveated_raster_pass());
    r.add(foveate_pass());
    r.add(dof_pass());
    r.add(distort_pass());
    r.add(present_pass());
    return r;
  }();
  return registry;
}

}  // namespace vrg::passes
