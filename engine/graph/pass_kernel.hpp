// The GPU side of a pass: created by the executor for each planned pass, it builds its pipelines once (prepare)
// and records its steps (record). It binds images the plan gives it and never writes a barrier.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "graph/plan.hpp"

namespace vrg::gpu {
class Buffer;
class Context;
class Image;
}  // namespace vrg::gpu

namespace vrg::graph {

struct KernelContext {
  gpu::Context& gpu;
  const Plan& plan;
  const PlannedPass& pass;
  const std::vector<gpu::Image*>& images;  // by plan resource index
  const std::vector<gpu::Buffer*>& buffers;  // by plan resource index; null for images

  // The image bound to a slot or scratch name of this pass.
  gpu::Image& image(const std::string& binding) const;
  gpu::Buffer& buffer(const std::string& binding) const;  // a scratch buffer (ScratchSpec::buffer_bytes)
  const PlannedResource& resource(const std::string& binding) const;
  bool connected(const std::string& binding) const;
  // A debug name for an object this pass creates: "PASS: WHAT".
  std::string name(std::string_view what) const { return pass.name + ": " + std::string(what); }
};

class PassKernel {
 public:
  virtual ~PassKernel() = default;
  virtual void prepare(const KernelContext& k) = 0;
  virtual void record(const KernelContext& k, VkCommandBuffer cmd, int step) = 0;
  // Before each frame is submitted (the frame's commands are recorded once): per-frame uniforms, such as a spin.
  virtual void update(const KernelContext&, long long /*frame*/) {}
};

}  // namespace vrg::graph
