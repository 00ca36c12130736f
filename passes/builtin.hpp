// Every pass type vrgraph ships.
#pragma once

#include "graph/pass_schema.hpp"

namespace vrg::passes {

const graph::PassRegistry& builtin_registry();

// Each pass folder provides one of these.
graph::PassType pattern_pass();
graph::PassType gaussian_pass();
graph::PassType convert_pass();
graph::PassType copy_pass();
graph::PassType anaglyph_pass();
graph::PassType raster_pass();
graph::PassType foveated_raster_pass();
graph::PassType foveate_pass();
graph::PassType dof_pass();
graph::PassType distort_pass();
graph::PassType present_pass();  // internal: the compiler inserts it

}  // namespace vrg::passes
