// The foveation plan of a foveated_raster pass, from its parameters and the display profile: one function, used by
// the schema (to size the layer images at compile time) and by the kernel (to render them), so both agree.
#pragma once

#include <cstdint>
#include <vector>

#include "core/format.hpp"
#include "graph/params.hpp"
#include "optics/foveation.hpp"
#include "optics/profile.hpp"

namespace vrg::passes {

optics::FoveationPlan foveated_layers(const graph::ParamSet& params, const optics::DisplayProfile& profile,
                                      Extent display);

// Push constants of shaders/foveate_composite.comp, shared by both foveation passes.
struct CompositePush {
  int32_t rect[4];    // the layer's square in display pixels
  int32_t origin[2];  // exact: where the square starts in the layer image
  float blend_px;     // 0: write (the outermost layer), else blend over what is there
  int32_t exact;      // read one texel per pixel from a full-size image
};

// Parameter entries shared by the foveation passes: m, w0, gaze, layers, s2..s4, scheme.
std::vector<graph::ParamSpec> foveation_params();

}  // namespace vrg::passes
