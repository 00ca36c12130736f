#include "passes/foveated_raster/layer_input.hpp"

#include <stdexcept>

#include "optics/profile.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "passes/raster/camera.hpp"

namespace vrg::passes {

LayerInput::LayerInput(const graph::KernelContext& k, const std::string& slot) : pushes_(k.slots) {
  const graph::PlannedPass* producer = k.layers_producer(slot);
  if (!producer) throw std::logic_error("pass '" + k.pass.name + "': '" + slot + "' is not read as layers");
  images_ = k.layers(slot);
  size_ = k.resource(slot).size;
  rest_ = foveated_layers(producer->params, *k.plan.display_profile, size_);
  geometry_ = foveated_geometry(producer->params, *k.plan.display_profile, size_);
  if (rest_.layers.size() != images_.size() || images_.size() > kMaxLayers)
    throw std::logic_error("pass '" + k.pass.name + "': '" + slot + "' has " + std::to_string(images_.size()) +
                           " layer images for a plan of " + std::to_string(rest_.layers.size()));
  eye_ = eye_index(producer->params);
  fovea_full_ = fovea_full_size(rest_, 0);
  blend_px_ = float(producer->params.number("blend_px"));
  for (int s = 0; s < k.slots; ++s) update(s, {});
}

std::vector<gpu::SpecConstant> LayerInput::spec() const {
  return {{40, int32_t(images_.size())},
          {41, fovea_full_ ? 1 : 0},
          gpu::SpecConstant::of_float(42, blend_px_),
          {43, int32_t(size_.width)},
          {44, int32_t(size_.height)}};
}

bool LayerInput::update(int slot, const graph::FrameInputs& inputs) {
  const optics::FoveationPlan plan = frame_layers(rest_, geometry_, inputs, eye_);
  LayerSetPush p{};
  for (size_t i = 0; i < plan.layers.size(); ++i) {
    const optics::LayerPlan& l = plan.layers[i];
    p.rect[i][0] = l.x0, p.rect[i][1] = l.y0, p.rect[i][2] = l.x1, p.rect[i][3] = l.y1;
    p.size[i][0] = int32_t(l.render_px.width), p.size[i][1] = int32_t(l.render_px.height);
  }
  return pushes_.set(slot, p);
}

}  // namespace vrg::passes
