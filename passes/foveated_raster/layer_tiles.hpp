// A pass reading a foveated layer set (docs/foveation.md, "Reading the layers"), sorted by tile: the distortion, the
// display step (`convert`, passes/foveated_raster/layer_resolve.hpp) and the depth of field (its sharp color, and its
// classification by 64x16 blocks). lavapipe runs both sides of every branch (docs/platform.md), so a shader that picks
// its layers per pixel pays the loads of all of them. Instead each 8x8 tile of the reader's output is sorted, each
// frame, by what its samples need: one layer only (inside that layer's square beyond its blend band, and clear of
// every finer square), one layer blended over the next coarser one only (in a band, where that one weighs fully),
// or the whole set. Each kind is then one dispatch over its tile list, with the layers fixed for its pipeline, so
// most of the output reads one layer with four loads, as it reads a composite, and a band two layers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <functional>
#include <memory>

#include "core/format.hpp"
#include "gpu/compute_kernel.hpp"
#include "gpu/resources.hpp"
#include "graph/params.hpp"
#include "passes/common.hpp"
#include "passes/foveated_raster/layer_input.hpp"

namespace vrg::passes {

inline constexpr uint32_t kLayerTile = 8;    // the readers' workgroup (shaders/distort.comp, convert.comp)
// Workgroups per dispatch of a list (one row of them; a longer list is dispatched in parts): as many as any device
// takes along x.
inline constexpr uint32_t kTileRow = kMaxGroupsX;

// Where a tile's samples land in the eye image (all three channels), in the image's pixels; also a layer's square.
struct SampleBox {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The layer every sample in `box` reads with weight 1 and nothing finer over it, or -1 when it needs the blend of
// several (shaders/foveated_layers.glsl: layer_weight) or the layer's square is under 8 px wide or tall (the
// register-blocked rows of a reader assume 8 or more, passes::upsample_row). `layers` of the set, `blend_px`, the
// image's `size`.
int tile_layer(const SampleBox& box, const LayerSetPush& squares, size_t layers, double blend_px, Extent size);
// For a box tile_layer gives -1: the layer k whose band it lies in when the samples need only layer k blended
// over layer k + 1 (nothing finer than k touches the box, and k + 1 weighs 1 under all of it), or -1.
int tile_pair(const SampleBox& box, const LayerSetPush& squares, size_t layers, double blend_px, Extent size);

// The readers' `layer_tiles` parameter: `sorted` (each tile reads only the layers it needs, the default) or
// `blended` (every tile blends the whole set: the same values, slower; a check of the sorting, and its cost).
graph::ParamSpec layer_tiles_param();
bool blends_every_tile(const graph::ParamSet& params);  // layer_tiles: blended

// A reader's tile lists, each read by a kernel of its own, by mode: -1 the blended list, 0 .. layers - 1 each
// layer's alone, then pair_mode(layers, k) for layer k over layer k + 1 (k < layers - 1).
inline size_t list_count(size_t layers) { return 2 * layers; }
inline int pair_mode(size_t layers, int k) { return int(layers) + k; }

// The sample boxes of a reader that samples the layer set at its own pixel centres (the display step): each
// `tile_w` x `tile_h` tile of a `size` output, row by row, with `margin` pixels around it.
std::vector<SampleBox> pixel_tile_boxes(Extent size, double margin, uint32_t tile_w = kLayerTile,
                                        uint32_t tile_h = kLayerTile);

// The push constants of a tile list's dispatch (shaders/layer_reader.glsl: distort, convert, dof).
struct TiledPush {
  LayerSetPush layers;
  uint32_t first, count;
};

// The kernels of a reader's tile lists, by mode (list_count): the blended list's, then, up to `last_layer` (the
// set's last layer, or -1 for the blended list only), each layer's alone (LAYER_ONLY, constant 45 of
// shaders/foveated_layers.glsl) and each pair's (LAYER_PAIR, constant 49). `spec` holds the reader's other
// constants, LayerInput::spec() among them, and `more(mode)` any that differ by list; `bind` writes each kernel's
// descriptors. Push constants: TiledPush.
std::vector<std::unique_ptr<gpu::ComputeKernel>> list_kernels(
    gpu::Context& ctx, const std::string& shader, const std::vector<VkDescriptorType>& bindings,
    const std::vector<gpu::SpecConstant>& spec, int last_layer, const std::string& name,
    const std::function<void(gpu::ComputeKernel&)>& bind,
    const std::function<std::vector<gpu::SpecConstant>(int mode)>& more = nullptr);

class LayerTiles {
 public:
  // `boxes`: per tile of a viewport `tiles_x` tiles wide, row by row. `blend_all`: every tile goes to the blended
  // list whatever the squares (a timewarp moves the samples; `layer_tiles: blended`).
  LayerTiles(gpu::Context& ctx, int slots, std::vector<SampleBox> boxes, uint32_t tiles_x, size_t layers,
             double blend_px, Extent image, bool blend_all, const std::string& name);
  // Sorts the tiles for frame slot `slot` by the frame's squares. The lists' lengths change with the squares, so a
  // slot whose squares moved is recorded again.
  void update(int slot, const LayerSetPush& squares);
  // list_kernels' `last_layer` for this reader: the set's last layer, or -1 when every tile blends.
  int last_list_layer() const { return blend_all_ ? -1 : int(layers_) - 1; }
  // The list of mode `mode` (list_count): where it starts in buffer(), in uint32 entries (each tile x | y << 16),
  // and its length.
  uint32_t first(int slot, int mode) const { return first_[size_t(slot)][size_t(mode + 1)]; }
  uint32_t count(int slot, int mode) const { return count_[size_t(slot)][size_t(mode + 1)]; }
  const gpu::Buffer& buffer() const { return buffer_; }
  size_t layers() const { return layers_; }
  // Records slot `slot`'s lists, each dispatched by `kernels[mode + 1]` (list_kernels) with a TiledPush, in parts
  // of at most kTileRow workgroups: one workgroup per tile, or per `tiles_per_group(mode)` tiles.
  void dispatch(VkCommandBuffer cmd, int slot, const LayerSetPush& squares,
                const std::vector<std::unique_ptr<gpu::ComputeKernel>>& kernels,
                const std::function<uint32_t(int mode)>& tiles_per_group = nullptr) const;

 private:
  std::vector<SampleBox> boxes_;
  uint32_t tiles_x_;
  size_t layers_;
  double blend_px_;
  Extent image_;
  bool blend_all_;
  gpu::Buffer buffer_;
  std::vector<std::vector<uint32_t>> first_, count_;  // by slot, then mode + 1
  std::vector<bool> sorted_;                          // by slot: update has filled it (once is enough with blend_all)
  std::vector<std::vector<uint32_t>> lists_;          // update's, kept for their capacity
};

}  // namespace vrg::passes
