#include "passes/foveated_raster/composite.hpp"

#include <cmath>

#include "passes/common.hpp"

namespace vrg::passes {

namespace {
constexpr uint32_t kUpsampleBlock = 8;  // BLOCK in shaders/foveate_upsample.comp
}

LayerComposite::LayerComposite(const graph::KernelContext& k, const optics::FoveationPlan& plan, double blend_px,
                               const std::function<std::string(size_t)>& image,
                               const std::function<bool(size_t)>& full_size, const std::string& target) {
  size_ = k.resource(target).size;
  blend_px_ = float(blend_px);
  pushes_.resize(k.slots);
  const size_t n = plan.layers.size();
  const std::vector<VkDescriptorType> two(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
  for (size_t c = 0; c < n; ++c) {
    const size_t i = n - 1 - c;
    const optics::LayerPlan& l = plan.layers[i];
    const bool exact = full_size(i);
    exact_.push_back(exact);
    if (c == 0 && !exact && l.render_px.width < size_.width) {
      const int window = int(std::ceil(kUpsampleBlock * double(l.render_px.width) / size_.width)) + 2;
      upsample_.emplace(k.gpu, shader_for("foveate_upsample", k.resource(image(i)).format), two, 0u,
                        std::vector<gpu::SpecConstant>{{0, window}}, k.name("upsample layer" + std::to_string(i)));
      upsample_->bind_storage_image(0, k.image(image(i)));
      upsample_->bind_storage_image(1, k.image(target));
      kernels_.emplace_back(nullptr);  // the upsample stands in for it
      continue;
    }
    // The blend reads `target` back, so its format qualifier must be the target's own.
    const std::string shader = k.resource(target).format == Format::r32f
                                   ? std::string("foveate_composite_into_r32f")
                                   : shader_for("foveate_composite", k.resource(image(i)).format);
    kernels_.push_back(std::make_unique<gpu::ComputeKernel>(
        k.gpu, shader, two, uint32_t(sizeof(CompositePush)),
        std::vector<gpu::SpecConstant>{}, k.name("composite layer" + std::to_string(i))));
    kernels_.back()->bind_storage_image(0, k.image(image(i)));
    kernels_.back()->bind_storage_image(1, k.image(target));
  }
  for (int slot = 0; slot < k.slots; ++slot) set_plan(slot, plan);
}

std::vector<CompositePush> LayerComposite::pushes_for(const optics::FoveationPlan& plan) const {
  std::vector<CompositePush> out;
  const size_t n = plan.layers.size();
  for (size_t c = 0; c < n; ++c) {
    const optics::LayerPlan& l = plan.layers[n - 1 - c];
    out.push_back({{l.x0, l.y0, l.x1, l.y1},
                   {l.x0, l.y0},
                   c == 0 ? 0.0f : blend_px_,
                   exact_[c] ? 1 : 0,
                   {int32_t(l.render_px.width), int32_t(l.render_px.height)}});
  }
  return out;
}

bool LayerComposite::set_plan(int slot, const optics::FoveationPlan& plan) { return pushes_.set(slot, pushes_for(plan)); }

void LayerComposite::record(VkCommandBuffer cmd, size_t c, int slot) const {
  if (c == 0 && upsample_) {
    upsample_->dispatch(cmd, groups(groups(size_.width, kUpsampleBlock), 8), groups(size_.height, 8));
    return;
  }
  const CompositePush& push = pushes_[slot][c];
  if (push.rect[2] <= push.rect[0] || push.rect[3] <= push.rect[1]) return;  // a layer empty this frame
  kernels_[c]->dispatch(cmd, groups(uint32_t(push.rect[2] - push.rect[0]), 8),
                        groups(uint32_t(push.rect[3] - push.rect[1]), 8), &push);
}

}  // namespace vrg::passes
