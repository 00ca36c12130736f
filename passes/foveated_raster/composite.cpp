#include "passes/foveated_raster/composite.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "gpu/resources.hpp"
#include "passes/common.hpp"

namespace vrg::passes {

namespace {
constexpr uint32_t kUpsampleBlock = 8;  // BLOCK in shaders/foveate_upsample.comp
constexpr int kBlockedWidth = 64;        // the narrowest square an inner layer is upsampled blocked over

using Rect = std::array<int32_t, 4>;  // x0, y0, x1, y1
bool empty(const Rect& r) { return r[2] <= r[0] || r[3] <= r[1]; }

// The pixels of a layer's square that its composite writes without reading what is under it: those whose centre
// lies blend_px or more inside each edge that is not the image's border (shaders/common.glsl, inner_edge_distance).
Rect unblended(const optics::LayerPlan& l, double blend_px, Extent image) {
  if (l.empty()) return {};
  Rect r{l.x0, l.y0, l.x1, l.y1};
  // Centre p + 1/2 at least blend_px inside: p >= x0 + blend - 1/2, and p <= x1 - blend - 1/2.
  if (l.x0 > 0) r[0] = int32_t(std::ceil(l.x0 + blend_px - 0.5));
  if (l.y0 > 0) r[1] = int32_t(std::ceil(l.y0 + blend_px - 0.5));
  if (l.x1 < int(image.width)) r[2] = int32_t(std::floor(l.x1 - blend_px - 0.5)) + 1;
  if (l.y1 < int(image.height)) r[3] = int32_t(std::floor(l.y1 - blend_px - 0.5)) + 1;
  return r;
}

// `a` less `b`, as up to four rectangles: the bands above and below `b`, then beside it.
std::vector<Rect> subtract(const Rect& a, const Rect& b) {
  if (empty(b)) return {a};
  const Rect c{std::max(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::min(a[3], b[3])};
  if (empty(c)) return {a};
  std::vector<Rect> out;
  for (const Rect& r : {Rect{a[0], a[1], a[2], c[1]}, Rect{a[0], c[3], a[2], a[3]}, Rect{a[0], c[1], c[0], c[3]},
                        Rect{c[2], c[1], a[2], c[3]}})
    if (!empty(r)) out.push_back(r);
  return out;
}

// shaders/foveate_upsample.comp's push constants are the general kernel's without the blend width.
constexpr uint32_t kBlockedPushBytes = uint32_t(offsetof(CompositePush, blend_px));
static_assert(kBlockedPushBytes == 120);

// `rects` for workgroups of group_w x group_h pixels (shaders/area_groups.glsl).
AreaList area_list(const std::vector<Rect>& rects, uint32_t group_w, uint32_t group_h) {
  if (rects.size() > kCompositeAreas) throw std::logic_error("composite: more parts than a dispatch holds");
  AreaList list{};
  int32_t start[kCompositeAreas + 1] = {};
  for (size_t a = 0; a < kCompositeAreas; ++a) {
    uint32_t n = 0;
    if (a < rects.size()) {
      std::copy(rects[a].begin(), rects[a].end(), list.areas[a]);
      if (!empty(rects[a])) {
        list.columns[a] = int32_t(groups(uint32_t(rects[a][2] - rects[a][0]), group_w));
        n = uint32_t(list.columns[a]) * groups(uint32_t(rects[a][3] - rects[a][1]), group_h);
      }
    }
    start[a + 1] = start[a] + int32_t(n);
  }
  list.first[0] = start[kCompositeAreas];
  for (size_t a = 1; a < kCompositeAreas; ++a) list.first[a] = start[a];
  return list;
}

// The grid of a dispatch over a list: its workgroups in rows of at most kMaxGroupsX, the rows as full as the count
// allows.
std::array<uint32_t, 2> area_grid(const AreaList& list) {
  const uint32_t n = uint32_t(list.first[0]), rows = groups(n, kMaxGroupsX);
  return {rows ? groups(n, rows) : 0, rows};
}

}  // namespace

LayerComposite::LayerComposite(const graph::KernelContext& k, const optics::FoveationPlan& plan, double blend_px,
                               const std::function<std::string(size_t)>& image,
                               const std::function<bool(size_t)>& full_size, const std::string& target) {
  size_ = k.resource(target).size;
  blend_px_ = float(blend_px);
  parts_.resize(k.slots);
  const size_t n = plan.layers.size();
  copy_ = n > 0 && composites_by_copy(full_size(0), k.resource(image(0)).format, k.resource(target).format);
  if (copy_) {
    fovea_ = k.image(image(0)).handle();
    target_ = k.image(target).handle();
  }
  const std::vector<VkDescriptorType> two(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
  const int width = int(size_.width);
  for (size_t c = 0; c < n; ++c) {
    const size_t i = n - 1 - c;
    const optics::LayerPlan& l = plan.layers[i];
    const bool exact = full_size(i);
    const std::string format = std::string(format_name(k.resource(image(i)).format));
    // A layer coarser than the image is upsampled register-blocked where nothing is blended (upsample_row), unless
    // the pass asks for the general kernel everywhere (`upsample: general`, which gives the same values). The
    // outermost layer's square is always the image; an inner one is upsampled blocked where it is at least
    // kBlockedWidth wide, which keeps its bounds within 1/kBlockedWidth texels of each other.
    const bool blocks = !exact && l.sampling_factor > 1.0 && k.pass.params.choice("upsample") != "general" &&
                        (c == 0 || width >= kBlockedWidth);
    // The finest layer's general kernel covers one rectangle (its whole square) unless its band is all it writes:
    // the rest copied, or upsampled blocked.
    single_.push_back(i == 0 && !copy_ && !blocks);
    // The blend reads `target` back, so its format qualifier must be the target's own.
    const std::string shader = k.resource(target).format == Format::r32f ? std::string("foveate_composite_into_r32f")
                                                                          : "foveate_composite_" + format;
    // How it reads the layer, and whether it blends (every layer but the outermost), are fixed for its pipeline.
    kernels_.push_back(std::make_unique<gpu::ComputeKernel>(
        k.gpu, shader, two, uint32_t(sizeof(CompositePush)),
        std::vector<gpu::SpecConstant>{{0, exact ? 1 : 0}, {1, c > 0 ? 1 : 0}, {9, single_.back() ? 1 : int(kCompositeAreas)}},
        k.name("composite layer" + std::to_string(i))));
    kernels_.back()->bind_storage_image(0, k.image(image(i)));
    kernels_.back()->bind_storage_image(1, k.image(target));
    if (!blocks) {
      blocked_.emplace_back(nullptr);
      continue;
    }
    const UpsampleRow u = layer_upsample_row(plan, i, width, kBlockedWidth);
    blocked_.push_back(std::make_unique<gpu::ComputeKernel>(k.gpu, "foveate_upsample_" + format, two, kBlockedPushBytes,
                                                            std::vector<gpu::SpecConstant>{{0, u.window},
                                                                gpu::SpecConstant::of_float(1, u.texels_min),
                                                                gpu::SpecConstant::of_float(2, u.texels_max)},
                                                            k.name("upsample layer" + std::to_string(i))));
    blocked_.back()->bind_storage_image(0, k.image(image(i)));
    blocked_.back()->bind_storage_image(1, k.image(target));
  }
  for (int slot = 0; slot < k.slots; ++slot) set_plan(slot, plan);
}

std::vector<std::vector<LayerComposite::Part>> LayerComposite::parts_for(const optics::FoveationPlan& plan) const {
  std::vector<std::vector<Part>> out;
  const size_t n = plan.layers.size();
  for (size_t c = 0; c < n; ++c) {
    const size_t i = n - 1 - c;
    const optics::LayerPlan& l = plan.layers[i];
    std::vector<Part> parts;
    if (l.empty()) {  // off the image this frame
      out.push_back(parts);
      continue;
    }
    const CompositePush base{{}, {l.x0, l.y0, l.x1, l.y1}, {int32_t(l.render_px.width), int32_t(l.render_px.height)},
                             blend_px_};
    // One dispatch of each kernel, over all of its rectangles (the copy: one rectangle).
    auto add = [&](const std::vector<Rect>& rects, Kind kind) {
      if (rects.empty()) return;
      Part p{base, kind};
      p.push.parts = kind == Kind::blocked ? area_list(rects, 8 * kUpsampleBlock, 8) : area_list(rects, 8, 8);
      parts.push_back(p);
    };
    const Rect square{l.x0, l.y0, l.x1, l.y1};
    // The next finer layer writes its own unblended part without reading what is under it.
    const Rect next = i > 0 ? unblended(plan.layers[i - 1], blend_px_, size_) : Rect{};
    const bool blocked = blocked_[c] && l.render_px.width < uint32_t(l.x1 - l.x0) &&
                         l.render_px.height < uint32_t(l.y1 - l.y0) && l.x1 - l.x0 >= kBlockedWidth && l.y1 - l.y0 >= 8;
    if (i == 0 && copy_) {
      // The fovea's band blended by the general kernel, its interior copied by transfer.
      const Rect own = unblended(l, blend_px_, size_);
      add(subtract(square, own), Kind::general);
      if (!empty(own)) add({own}, Kind::copy);
    } else if (!blocked) {
      // The general kernel over the whole square, blending where it must: splitting off the band would save the
      // interior one load a pixel but cost another dispatch, about 0.05 to 0.1 ms on lavapipe (docs/platform.md).
      add(subtract(square, next), Kind::general);
    } else {
      // The band blended by the general kernel (the outermost layer has none), the rest upsampled.
      const Rect own = c == 0 ? square : unblended(l, blend_px_, size_);
      if (c > 0) add(subtract(square, own), Kind::general);
      if (!empty(own)) add(subtract(own, next), Kind::blocked);
    }
    out.push_back(std::move(parts));
  }
  return out;
}

bool LayerComposite::set_plan(int slot, const optics::FoveationPlan& plan) { return parts_.set(slot, parts_for(plan)); }

void LayerComposite::record(VkCommandBuffer cmd, size_t c, int slot) const {
  for (const Part& p : parts_[slot][c]) {
    if (p.kind == Kind::copy) continue;  // record_copy
    if (p.kind == Kind::general) {
      // A kernel over one rectangle has that rectangle's grid (AREA_COUNT 1).
      const int32_t* a = p.push.parts.areas[0];
      const auto grid = single_[c]
                            ? std::array<uint32_t, 2>{groups(uint32_t(a[2] - a[0]), 8), groups(uint32_t(a[3] - a[1]), 8)}
                            : area_grid(p.push.parts);
      kernels_[c]->dispatch(cmd, grid[0], grid[1], &p.push);
      continue;
    }
    const auto grid = area_grid(p.push.parts);
    blocked_[c]->dispatch(cmd, grid[0], grid[1], &p.push);
  }
}

// The fovea is a full-size image, so the copy reads the rectangle it writes.
void LayerComposite::record_copy(VkCommandBuffer cmd, int slot) const {
  if (parts_[slot].empty()) return;
  for (const Part& p : parts_[slot].back()) {
    if (p.kind != Kind::copy) continue;
    const int32_t* a = p.push.parts.areas[0];
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = region.srcSubresource;
    region.srcOffset = {a[0], a[1], 0};
    region.dstOffset = region.srcOffset;
    region.extent = {uint32_t(a[2] - a[0]), uint32_t(a[3] - a[1]), 1};
    vkCmdCopyImage(cmd, fovea_, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                   &region);
  }
}

}  // namespace vrg::passes
