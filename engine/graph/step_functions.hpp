// What a declared step does on the GPU: the function that records it, an optional per-frame hook and an optional
// floor estimate. A pass's
// schema declares them with its steps (graph/pass_schema.hpp), the compiler checks every step has a record
// function and the plan carries them, so no kernel works out which step it is by its index. GPU-free: the
// argument types are defined in graph/pass_kernel.hpp.
#pragma once

#include <functional>

namespace vrg::graph {

class PassKernel;
struct StepRecording;
struct FrameUpdate;
struct FloorQuery;

using StepRecordFn = std::function<void(PassKernel&, const StepRecording&)>;
using StepUpdateFn = std::function<void(PassKernel&, FrameUpdate&)>;
// A step's floor for `vrgraph bench` (graph/pass_schema.hpp: PassSchema::floor_bytes, FloorQuery).
using StepFloorFn = std::function<double(const FloorQuery&)>;

// A record function that calls `f(kernel, recording)` on the pass's own kernel type K (which derives from
// PassKernel), so each step names the member it runs: f is a callable or a member function of K
// (`records<CopyKernel>(&CopyKernel::record)`).
template <class K, class F>
StepRecordFn records(F f) {
  return [f](PassKernel& k, const StepRecording& r) { std::invoke(f, static_cast<K&>(k), r); };
}
template <class K, class F>
StepUpdateFn updates(F f) {
  return [f](PassKernel& k, FrameUpdate& u) { std::invoke(f, static_cast<K&>(k), u); };
}

}  // namespace vrg::graph
