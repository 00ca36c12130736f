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

}  // namespace

int tile_layer(const SampleBox& in, const LayerSetPush& squares, size_t layers, double blend_px, Extent size) {
  // Samples outside the image are black whatever the layers hold.
  const SampleBox box{std::max(in.x0, 0.0), std::max(in.y0, 0.0), std::min(in.x1, double(size.width)),
                      std::min(in.y1, double(size.height))};
  for (size_t k = 0; k + 1 < layers; ++k) {
    const SampleBox r = square(squares, k);
    if (!overlaps(box, r)) continue;
    if (r.x1 - r.x0 < 8 || r.y1 - r.y0 < 8) return -1;
    // The finest square the box touches: it must lie where that layer's weight is 1 (blend_px inside each edge
    // that is not the image's border), or the samples blend.
    const SampleBox core{r.x0 > 0 ? r.x0 + blend_px : r.x0, r.y0 > 0 ? r.y0 + blend_px : r.y0,
                    r.x1 < size.width ? r.x1 - blend_px : r.x1, r.y1 < size.height ? r.y1 - blend_px : r.y1};
    const bool inside = box.x0 >= core.x0 && box.y0 >= core.y0 && box.x1 < core.x1 && box.y1 < core.y1;
    return inside ? int(k) : -1;
  }
  return size.width < 8 || size.height < 8 ? -1 : int(layers) - 1;  // the outermost alone
}

LayerTiles::LayerTiles(gpu::Context& ctx, int slots, std::vector<SampleBox> boxes, uint32_t tiles_x, size_t layers,
                       double blend_px, Extent image, const std::string& name)
    : boxes_(std::move(boxes)),
      tiles_x_(tiles_x),
      layers_(layers),
      blend_px_(blend_px),
      image_(image),
      buffer_(ctx, std::max<VkDeviceSize>(4, VkDeviceSize(slots) * boxes_.size() * sizeof(uint32_t)),
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, name, gpu::BufferMemory::upload),
      first_(size_t(slots), std::vector<uint32_t>(layers + 1, 0)),
      count_(size_t(slots), std::vector<uint32_t>(layers + 1, 0)) {}

void LayerTiles::update(int slot, const LayerSetPush& squares, bool blend_all) {
  std::vector<std::vector<uint32_t>> lists(layers_ + 1);
  for (uint32_t t = 0; t < boxes_.size(); ++t) {
    const int k = blend_all ? -1 : tile_layer(boxes_[t], squares, layers_, blend_px_, image_);
    lists[size_t(k + 1)].push_back((t % tiles_x_) | (t / tiles_x_) << 16);
  }
  auto* out = static_cast<uint32_t*>(buffer_.mapped()) + size_t(slot) * boxes_.size();
  uint32_t at = uint32_t(size_t(slot) * boxes_.size());
  for (size_t k = 0; k < lists.size(); ++k) {
    first_[size_t(slot)][k] = at;
    count_[size_t(slot)][k] = uint32_t(lists[k].size());
    if (!lists[k].empty()) std::memcpy(out, lists[k].data(), lists[k].size() * sizeof(uint32_t));
    out += lists[k].size();
    at += uint32_t(lists[k].size());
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
    const std::function<std::vector<gpu::SpecConstant>(int layer)>& more) {
  std::vector<std::unique_ptr<gpu::ComputeKernel>> out;
  for (int layer = -1; layer <= last_layer; ++layer) {
    std::vector<gpu::SpecConstant> mode = spec;
    mode.push_back({45, layer});
    if (more)
      for (const gpu::SpecConstant& c : more(layer)) mode.push_back(c);
    out.push_back(std::make_unique<gpu::ComputeKernel>(
        ctx, shader, bindings, uint32_t(sizeof(TiledPush)), mode,
        name + (layer < 0 ? std::string(" blended") : " layer" + std::to_string(layer))));
    bind(*out.back());
  }
  return out;
}

void LayerTiles::dispatch(VkCommandBuffer cmd, int slot, const LayerSetPush& squares,
                          const std::vector<std::unique_ptr<gpu::ComputeKernel>>& kernels,
                          const std::function<uint32_t(int layer)>& tiles_per_group) const {
  for (int layer = -1; layer < int(layers_); ++layer) {
    const uint32_t n = count(slot, layer), per = tiles_per_group ? tiles_per_group(layer) : 1;
    // One dispatch per kTileRow workgroups, the last one only as long as what is left: a grid of whole rows would
    // leave up to a row of idle workgroups, which lavapipe still starts.
    for (uint32_t done = 0; done < n; done += kTileRow * per) {
      const uint32_t tiles = std::min(n - done, kTileRow * per);
      const TiledPush push{squares, first(slot, layer) + done, tiles};
      kernels[size_t(layer + 1)]->dispatch(cmd, (tiles + per - 1) / per, 1, &push, slot);
    }
  }
}

}  // namespace vrg::passes
