// A foveated layer set resolved into an image at its pixel centres, by tile lists (docs/foveation.md, "Reading the
// layers"): each pixel is the set's sample at its centre, which is the composite's pixel bit for bit outside the
// blend bands. The display step (`convert`) writes the panel's image this way instead of converting a composite,
// and `dof` its sharp color. Tiles that read one coarse layer alone are written a row at a time from a window of
// that layer's texels (shaders/upsample_row.glsl), 8 tiles per workgroup; the others a pixel per invocation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/foveated_raster/layer_input.hpp"
#include "passes/foveated_raster/layer_tiles.hpp"

namespace vrg::passes {

class LayerResolve {
 public:
  // `slot` of the pass behind `k` is read as layers; `dst` is written at every pixel (the layer image's size).
  // `spec`: shaders/convert.comp's constants 0 and 1 (a single-channel source, the clamp).
  LayerResolve(const graph::KernelContext& k, const std::string& slot, const gpu::Image& dst,
               std::vector<gpu::SpecConstant> spec);
  // The frame's squares into slot `slot`; true when they moved, so the slot must be recorded again.
  bool update(int slot, const graph::FrameInputs& inputs);
  void record(VkCommandBuffer cmd, int slot) const;

 private:
  bool rows(int mode) const;  // a list (LayerTiles mode) read a row of 8 pixels per invocation
  LayerInput layers_;
  LayerTiles tiles_;
  std::vector<std::unique_ptr<gpu::ComputeKernel>> kernels_;
};

}  // namespace vrg::passes
