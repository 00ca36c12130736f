// The composite of foveation layers into a full-resolution image, shared by foveated_raster (rendered layers) and
// foveate (layers made from the image): the outermost layer first, over the whole image (the register-blocked
// upsample when it is smaller than the image), then each inner layer over its square, blended across blend_px.
// Each square is written in parts: its blend band by the general kernel, the rest by the register-blocked upsample
// where the layer is coarser than the image, and nothing where the next finer layer writes without blending. Each
// kernel is one dispatch over all of its parts.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/compute_kernel.hpp"
#include "graph/pass_kernel.hpp"
#include "optics/foveation.hpp"
#include "passes/foveated_raster/layers.hpp"

namespace vrg::passes {

class LayerComposite {
 public:
  // `image(i)` names layer i's image; `full_size(i)` says it is a full-size image read one texel per pixel at the
  // layer's square (the post-process fovea is the input itself). The images are written into binding `target`.
  LayerComposite(const graph::KernelContext& k, const optics::FoveationPlan& plan, double blend_px,
                 const std::function<std::string(size_t)>& image, const std::function<bool(size_t)>& full_size,
                 const std::string& target = "dst");
  // The plan of the frame in slot `slot` (the same layers as at construction, their squares moved with the
  // gaze); true when what the slot records changed.
  bool set_plan(int slot, const optics::FoveationPlan& plan);
  // Composite step c: 0 is the outermost layer, then inward.
  void record(VkCommandBuffer cmd, size_t c, int slot) const;
  // The step that copies the fovea's interior where it is a transfer copy (composites_by_copy,
  // composite_copy_step), with the fovea in TRANSFER_SRC and the target in TRANSFER_DST layout.
  void record_copy(VkCommandBuffer cmd, int slot) const;

 private:
  // One dispatch of a composite step over parts of its layer's square: the general kernel
  // (shaders/foveate_composite.comp, which blends), or the register-blocked upsample
  // (shaders/foveate_upsample.comp, which only writes).
  // Or the fovea's interior copied by transfer: the rectangle push.parts.areas[0] of the full-size fovea into the
  // same rectangle of the target.
  enum class Kind { general, blocked, copy };
  struct Part {
    CompositePush push;
    Kind kind = Kind::general;
    bool operator==(const Part&) const = default;
  };
  std::vector<std::vector<Part>> parts_for(const optics::FoveationPlan& plan) const;
  // By composite step: the general kernel, and the blocked one for a layer coarser than the image (else null).
  std::vector<std::unique_ptr<gpu::ComputeKernel>> kernels_, blocked_;
  std::vector<bool> single_;  // by composite step: its general kernel covers one rectangle (AREA_COUNT 1)
  graph::PerSlot<std::vector<std::vector<Part>>> parts_;
  float blend_px_ = 0;
  Extent size_{};
  bool copy_ = false;
  VkImage fovea_ = VK_NULL_HANDLE, target_ = VK_NULL_HANDLE;  // for the copy
};

}  // namespace vrg::passes
