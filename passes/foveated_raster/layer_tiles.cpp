#include "passes/foveated_raster/layer_tiles.hpp"

#include <algorithm>
#include <cstring>

namespace vrg::passes {
namespace {

SampleBox square(const LayerSetPush& s, size_t i) {
  return {double(s.rect[i][0]), double(s.rect[i][1]), double(s.rect[i][2]), double(s.rect[i][3])};
}
bool empty(const SampleBox& r) { return r.x1 <= r.x0 || r.y1 <= r.y0; }
bool overlaps(const SampleBox& b, const SampleBox& r) {
  return !empty(r) && b.x1 >= r.x0 && b.x0 < r.x1 && b.y1 >= r.y0 && b.y0 < r.y1;
}
// Whether every sample of `box` gives square r's layer weight 1: blend_px inside each edge that is not the image's
// border (shaders/foveated_layers.glsl, layer_weight).
bool in_core(const SampleBox& box, const SampleBox& r, double blend_px, Extent size) {
  const SampleBox core{r.x0 > 0 ? r.x0 + blend_px : r.x0, r.y0 > 0 ? r.y0 + blend_px : r.y0,
                       r.x1 < size.width ? r.x1 - blend_px : r.x1, r.y1 < size.height ? r.y1 - blend_px : r.y1};
  return box.x0 >= core.x0 && box.y0 >= core.y0 && box.x1 < core.x1 && box.y1 < core.y1;
}
// Samples outside the image are black whatever the layers hold, so only the part inside counts.
SampleBox clipped(const SampleBox& in, Extent size) {
  return {std::max(in.x0, 0.0), std::max(in.y0, 0.0), std::min(in.x1, double(size.width)),
          std::min(in.y1, double(size.height))};
}
// The finest inner square `box` touches, or -1 (only the outermost covers it).
int finest_touched(const SampleBox& box, const LayerSetPush& squares, size_t layers) {
  for (size_t k = 0; k + 1 < layers; ++k)
    if (overlaps(box, square(squares, k))) return int(k);
  return -1;
}

}  // namespace

graph::ParamSpec layer_tiles_param() {
  return {"layer_tiles", graph::ParamType::choice, "", 0, 0, graph::ParamValue{std::string("sorted")}, "",
          "reading a foveated layer set: sorted (each tile reads only the layers it needs) or blended (every tile "
          "blends the whole set: the same values, slower; docs/foveation.md)",
          {"sorted", "blended"}};
}

bool blends_every_tile(const graph::ParamSet& params) { return params.choice("layer_tiles") == "blended"; }

namespace {

// How a tile reads the set: the layer it reads alone, or the layer whose band it lies in over the next coarser
// one alone, or neither (-1 both: the whole set blends).
struct TileRead {
  int alone = -1, pair = -1;
};
TileRead classify(const SampleBox& in, const LayerSetPush& squares, size_t layers, double blend_px, Extent size) {
  const SampleBox box = clipped(in, size);
  const int k = finest_touched(box, squares, layers);
  if (k < 0) return {size.width < 8 || size.height < 8 ? -1 : int(layers) - 1};  // the outermost alone
  const SampleBox r = square(squares, size_t(k));
  // The finest square the box touches: where that layer's weight is 1 it is read alone (if 8 px or more).
  if (in_core(box, r, blend_px, size)) return {r.x1 - r.x0 < 8 || r.y1 - r.y0 < 8 ? -1 : k};
  // Else layer k blends over layer k + 1, which must weigh 1 under it: the outermost does everywhere.
  const bool coarser_full = size_t(k) + 2 == layers || in_core(box, square(squares, size_t(k) + 1), blend_px, size);
  return {-1, coarser_full ? k : -1};
}

}  // namespace

int tile_layer(const SampleBox& box, const LayerSetPush& squares, size_t layers, double blend_px, Extent size) {
  return classify(box, squares, layers, blend_px, size).alone;
}

int tile_pair(const SampleBox& box, const LayerSetPush& squares, size_t layers, double blend_px, Extent size) {
  return classify(box, squares, layers, blend_px, size).pair;
}

LayerTiles::LayerTiles(gpu::Context& ctx, int slots, std::vector<SampleBox> boxes, uint32_t tiles_x, size_t layers,
                       double blend_px, Extent image, bool blend_all, const std::string& name)
    : boxes_(std::move(boxes)),
      tiles_x_(tiles_x),
      layers_(layers),
      blend_px_(blend_px),
      image_(image),
      blend_all_(blend_all),
      buffer_(ctx, std::max<VkDeviceSize>(4, VkDeviceSize(slots) * boxes_.size() * sizeof(uint32_t)),
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, name, gpu::BufferMemory::upload),
      first_(size_t(slots), std::vector<uint32_t>(list_count(layers), 0)),
      count_(size_t(slots), std::vector<uint32_t>(list_count(layers), 0)),
      sorted_(size_t(slots), false),
      lists_(list_count(layers)) {}

void LayerTiles::update(int slot, const LayerSetPush& squares) {
  if (blend_all_ && sorted_[size_t(slot)]) return;  // the squares do not change the blended list
  sorted_[size_t(slot)] = true;
  for (std::vector<uint32_t>& l : lists_) l.clear();
  for (uint32_t t = 0; t < boxes_.size(); ++t) {
    int mode = -1;
    if (!blend_all_) {
      const TileRead r = classify(boxes_[t], squares, layers_, blend_px_, image_);
      mode = r.pair >= 0 ? pair_mode(layers_, r.pair) : r.alone;
    }
    lists_[size_t(mode + 1)].push_back((t % tiles_x_) | (t / tiles_x_) << 16);
  }
  auto* out = static_cast<uint32_t*>(buffer_.mapped()) + size_t(slot) * boxes_.size();
  uint32_t at = uint32_t(size_t(slot) * boxes_.size());
  for (size_t k = 0; k < lists_.size(); ++k) {
    first_[size_t(slot)][k] = at;
    count_[size_t(slot)][k] = uint32_t(lists_[k].size());
    if (!lists_[k].empty()) std::memcpy(out, lists_[k].data(), lists_[k].size() * sizeof(uint32_t));
    out += lists_[k].size();
    at += uint32_t(lists_[k].size());
  }
}

std::vector<SampleBox> pixel_tile_boxes(Extent size, double margin, uint32_t tile_w, uint32_t tile_h) {
  std::vector<SampleBox> out;
  for (uint32_t y = 0; y < size.height; y += tile_h)
    for (uint32_t x = 0; x < size.width; x += tile_w) {
      // The first and last pixel centres of the tile.
      const double x1 = std::min(x + tile_w, size.width) - 0.5, y1 = std::min(y + tile_h, size.height) - 0.5;
      out.push_back({x + 0.5 - margin, y + 0.5 - margin, x1 + margin, y1 + margin});
    }
  return out;
}

std::vector<std::unique_ptr<gpu::ComputeKernel>> list_kernels(
    gpu::Context& ctx, const std::string& shader, const std::vector<VkDescriptorType>& bindings,
    const std::vector<gpu::SpecConstant>& spec, int last_layer, const std::string& name,
    const std::function<void(gpu::ComputeKernel&)>& bind,
    const std::function<std::vector<gpu::SpecConstant>(int mode)>& more) {
  std::vector<std::unique_ptr<gpu::ComputeKernel>> out;
  // The blended list, each layer's alone, then (with every layer's list) each pair's: layer k over k + 1 only.
  const size_t layers = size_t(last_layer + 1);
  const int modes = last_layer < 0 ? 0 : int(list_count(layers)) - 1;
  for (int m = -1; m < modes; ++m) {
    const bool pair = m >= int(layers);
    std::vector<gpu::SpecConstant> constants = spec;
    constants.push_back({45, pair ? -1 : m});
    constants.push_back({49, pair ? m - int(layers) : -1});
    if (more)
      for (const gpu::SpecConstant& c : more(m)) constants.push_back(c);
    const std::string what = m < 0 ? " blended"
                             : pair ? " layers" + std::to_string(m - int(layers)) + "+" + std::to_string(m - int(layers) + 1)
                                    : " layer" + std::to_string(m);
    out.push_back(std::make_unique<gpu::ComputeKernel>(ctx, shader, bindings, uint32_t(sizeof(TiledPush)), constants,
                                                       name + what));
    bind(*out.back());
  }
  return out;
}

void LayerTiles::dispatch(VkCommandBuffer cmd, int slot, const LayerSetPush& squares,
                          const std::vector<std::unique_ptr<gpu::ComputeKernel>>& kernels,
                          const std::function<uint32_t(int layer)>& tiles_per_group) const {
  for (int mode = -1; mode + 1 < int(list_count(layers_)); ++mode) {
    const uint32_t n = count(slot, mode);
    if (n == 0) continue;  // also every list a blend_all reader has no kernel for
    const uint32_t per = tiles_per_group ? tiles_per_group(mode) : 1;
    // One dispatch per kTileRow workgroups, the last one only as long as what is left: a grid of whole rows would
    // leave up to a row of idle workgroups, which lavapipe still starts.
    for (uint32_t done = 0; done < n; done += kTileRow * per) {
      const uint32_t tiles = std::min(n - done, kTileRow * per);
      const TiledPush push{squares, first(slot, mode) + done, tiles};
      kernels[size_t(mode + 1)]->dispatch(cmd, (tiles + per - 1) / per, 1, &push, slot);
    }
  }
}

}  // namespace vrg::passes
