// A pass input read as a foveated layer set (docs/foveation.md, "Reading the layers"): the compiler binds a slot
// that takes layers to the layer images of the foveated_raster pass that would have composited them
// (graph::PlannedResource::layers). This gives the reading pass what shaders/foveated_layers.glsl needs: the
// images, the constants fixed for a pipeline and, each frame, the squares the layers cover, planned from the
// producing pass's own parameters and the frame's gaze exactly as that pass plans them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gpu/pipeline_layout.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/foveation.hpp"

namespace vrg::passes {

inline constexpr size_t kMaxLayers = 4;  // foveation_params' `layers` range; shaders/foveated_layers.glsl

struct LayerSetPush {  // shaders/foveated_layers.glsl, finest layer first
  int32_t rect[kMaxLayers][4];  // the square in the composite's pixels: x0, y0, x1, y1 (empty: x1 <= x0)
  int32_t size[kMaxLayers][2];  // the layer's render size this frame
  bool operator==(const LayerSetPush&) const = default;
};
static_assert(sizeof(LayerSetPush) == 96);

class LayerInput {
 public:
  // `slot` of the pass behind `k` must be read as layers (KernelContext::layers_producer is not null).
  LayerInput(const graph::KernelContext& k, const std::string& slot);
  // Specialization constants 40-44 of shaders/foveated_layers.glsl.
  std::vector<gpu::SpecConstant> spec() const;
  // The image bound at layer binding i (0..kMaxLayers-1): layer i, or the outermost for the bindings beyond it.
  const gpu::Image& image(size_t i) const { return *images_[std::min(i, images_.size() - 1)]; }
  // The frame's squares into slot `slot`; true when they changed (the push constants recorded there change).
  bool update(int slot, const graph::FrameInputs& inputs);
  const LayerSetPush& push(int slot) const { return pushes_[slot]; }
  double blend_px() const { return blend_px_; }  // the producing pass's
  const optics::FoveationPlan& rest_plan() const { return rest_; }  // the layers at the rest gaze
  bool fovea_full() const { return fovea_full_; }  // layer 0 is a full-size image read at image pixels

 private:
  std::vector<gpu::Image*> images_;
  optics::FoveationPlan rest_;
  optics::FoveationGeometry geometry_;
  int eye_ = 0;
  bool fovea_full_ = false;
  float blend_px_ = 0;
  Extent size_{};
  graph::PerSlot<LayerSetPush> pushes_;
};

}  // namespace vrg::passes
