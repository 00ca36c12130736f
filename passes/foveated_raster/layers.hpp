// The foveation plan of a foveated_raster pass, from its parameters and the display profile: one function, used by
// the schema (to size the layer images at compile time) and by the kernel (to render them), so both agree.
#pragma once

#include <vector>

#include "core/format.hpp"
#include "graph/params.hpp"
#include "optics/foveation.hpp"
#include "optics/profile.hpp"

namespace vrg::passes {

optics::FoveationPlan foveated_layers(const graph::ParamSet& params, const optics::DisplayProfile& profile,
                                      Extent display);

// Parameter entries shared by the foveation passes: m, w0, gaze, layers, s2..s4, scheme.
std::vector<graph::ParamSpec> foveation_params();

}  // namespace vrg::passes
