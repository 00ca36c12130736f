// The GPU side of a pass: created by the executor for each planned pass, it builds its pipelines and per-frame
// buffers once (prepare), takes each frame's inputs in its per-frame hook (update), and its steps record
// themselves (the record functions its schema declares, graph/step_functions.hpp). It binds the images the plan
// gives it and never writes a barrier.
//
// Frames in flight (docs/live.md): the executor keeps `slots` frames' worth of command buffers. Whatever the host
// writes per frame lives in per-slot storage (gpu::UniformRing, or a kernel's own per-slot copy of what it records),
// and a step records against one slot. A slot's commands are recorded once and reused while nothing in them
// changes; a hook that changes what it records for a slot (a push constant, a draw list, a dispatch size) says so
// with FrameUpdate::rerecord.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "graph/frame_inputs.hpp"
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
  const std::vector<gpu::Image*>& images;  // by plan resource index (an imported image: the frame's)
  const std::vector<gpu::Buffer*>& buffers;  // by plan resource index; null for images
  int slots = 1;                             // frames in flight

  // The image bound to a slot or scratch name of this pass.
  gpu::Image& image(const std::string& binding) const;
  gpu::Buffer& buffer(const std::string& binding) const;  // a scratch buffer (ScratchSpec::buffer_bytes)
  const PlannedResource& resource(const std::string& binding) const;
  bool connected(const std::string& binding) const;
  // An input slot read as layers (PlannedResource::layers): the layer images, finest first, and the pass that
  // renders them (its parameters plan their squares); empty and null for a slot that reads its image.
  std::vector<gpu::Image*> layers(const std::string& binding) const;
  const PlannedPass* layers_producer(const std::string& binding) const;
  // A debug name for an object this pass creates: "PASS: WHAT".
  std::string name(std::string_view what) const { return pass.name + ": " + std::string(what); }
};

// One step being recorded into a command buffer of frame slot `slot`.
struct StepRecording {
  const KernelContext& k;
  VkCommandBuffer cmd;
  int slot;
};

// The per-frame hook's view of a frame about to be recorded (or re-submitted) in slot `slot`.
struct FrameUpdate {
  const KernelContext& k;
  const FrameInputs& inputs;
  int slot;
  // Frames this executor submitted before this one: 0 on its first, whatever FrameInputs::frame says (a history
  // image starts undefined, so "the first frame" is the executor's, not the caller's numbering).
  long long submitted_before = 0;
  bool rerecord = false;  // set by a hook when what its pass records for `slot` differs from the last recording
};

class PassKernel {
 public:
  virtual ~PassKernel() = default;
  virtual void prepare(const KernelContext& k) = 0;
  // Before each frame: per-frame uniforms (head pose, gaze, time) into the slot's storage.
  virtual void update(FrameUpdate&) {}
  // What the pass did in the last frame it updated, for reports ("objects drawn", 3): the engine models only what
  // a scene requires, and these show it.
  virtual std::vector<std::pair<std::string, double>> counters() const { return {}; }
};

// A value a kernel records for each frame slot; set() says whether it changed (and the slot must be re-recorded).
template <class T>
class PerSlot {
 public:
  explicit PerSlot(int slots = 1) : values_(size_t(slots)) {}
  void resize(int slots) { values_.assign(size_t(slots), std::nullopt); }
  bool set(int slot, const T& v) {
    std::optional<T>& cur = values_[size_t(slot)];
    if (cur && *cur == v) return false;
    cur = v;
    return true;
  }
  const T& operator[](int slot) const { return *values_[size_t(slot)]; }
  bool has(int slot) const { return values_[size_t(slot)].has_value(); }

 private:
  std::vector<std::optional<T>> values_;
};

}  // namespace vrg::graph
