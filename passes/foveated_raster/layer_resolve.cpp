#include "passes/foveated_raster/layer_resolve.hpp"

#include "passes/common.hpp"
#include "passes/foveated_raster/layers.hpp"

namespace vrg::passes {

// The samples are the pixel centres themselves, so the tiles' boxes need no margin: a tile reads one layer alone
// when all its samples weigh that layer fully (a bilinear footprint past the square is clamped to it).
LayerResolve::LayerResolve(const graph::KernelContext& k, const std::string& slot, const gpu::Image& dst,
                           std::vector<gpu::SpecConstant> spec)
    : layers_(k, slot),
      tiles_(k.gpu, k.slots, pixel_tile_boxes(k.resource(slot).size, 0.0),
             groups(k.resource(slot).size.width, kLayerTile), k.layers(slot).size(), layers_.blend_px(),
             k.resource(slot).size, blends_every_tile(k.pass.params), k.name("tiles")) {
  for (int s = 0; s < k.slots; ++s) tiles_.update(s, layers_.push(s));
  for (const gpu::SpecConstant& c : layers_.spec()) spec.push_back(c);
  // The layers at bindings 2-5, the tile lists at 6 (binding 0, the composite's, is not in the layered shader; it
  // holds the finest layer so that every binding of the layout has an image).
  std::vector<VkDescriptorType> bindings(6, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
  bindings.push_back(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  kernels_ = list_kernels(
      k.gpu, shader_for("convert_layered", k.resource(slot).format), bindings, spec, tiles_.last_list_layer(),
      k.name("resolve"),
      [&](gpu::ComputeKernel& kernel) {
        kernel.bind_storage_image(0, layers_.image(0));
        kernel.bind_storage_image(1, dst);
        for (uint32_t i = 0; i < kMaxLayers; ++i) kernel.bind_storage_image(2 + i, layers_.image(i));
        kernel.bind_storage_buffer(6, tiles_.buffer());
      },
      // A list of tiles that read one coarse layer alone writes rows from a window of its texels (shaders/convert.comp,
      // ROW_WINDOW; upsample_row). Every other list: one pixel per invocation.
      [&](int mode) {
        if (!rows(mode)) return std::vector<gpu::SpecConstant>{{46, 0}};
        const UpsampleRow u = layer_upsample_row(layers_.rest_plan(), size_t(mode), int(k.resource(slot).size.width));
        return std::vector<gpu::SpecConstant>{{46, u.window}, gpu::SpecConstant::of_float(47, u.texels_min),
                                              gpu::SpecConstant::of_float(48, u.texels_max)};
      });
}

// The lists of one coarse layer alone (the modes below the pairs'; a full-size fovea is read a pixel each).
bool LayerResolve::rows(int mode) const {
  return mode >= 0 && size_t(mode) < tiles_.layers() && !(mode == 0 && layers_.fovea_full());
}

bool LayerResolve::update(int slot, const graph::FrameInputs& inputs) {
  if (!layers_.update(slot, inputs)) return false;
  tiles_.update(slot, layers_.push(slot));
  return true;
}

void LayerResolve::record(VkCommandBuffer cmd, int slot) const {
  tiles_.dispatch(cmd, slot, layers_.push(slot), kernels_, [this](int mode) { return rows(mode) ? kLayerTile : 1u; });
}

}  // namespace vrg::passes
