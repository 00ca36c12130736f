// What a pass type declares: its slots, its parameter schema, how its outputs are shaped, the scratch images it
// needs and the steps it records. The compiler reads only this; GPU work lives behind PassKernel.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "graph/access.hpp"
#include "graph/params.hpp"
#include "graph/step_functions.hpp"

namespace vrg::optics {
struct DisplayProfile;
}

namespace vrg::scene {
struct Scene;
}

namespace vrg::graph {

enum class PassKind { compute, raster };

struct SlotSpec {
  std::string name;
  Use use = Use::storage_read;
  std::vector<Format> formats;  // accepted formats
  std::string description;
  bool optional = false;
  std::string same_size_as;  // another input slot whose image must have the same size
  // The slot may read a foveated layer set (PassSchema::layers of the image's producer) instead of the composited
  // image, when the pass's boolean parameter `read_layers` is on (docs/foveation.md, "Reading the layers").
  bool reads_layers = false;
  // Optional, with reads_layers: a further condition on the pass's parameters (a mode of the pass that needs the
  // image itself, such as dof's half_res).
  std::function<bool(const ParamSet&)> layers_if;
};

struct ImageShape {
  Format format = Format::rgba16f;
  Extent size{};
  // An input read as a foveated layer set (SlotSpec::reads_layers): the image itself is never made, so the steps
  // read the layers (storage images) instead.
  bool layers = false;
};

// What a pass says about one of its outputs.
struct OutputShape {
  Format format = Format::rgba16f;
  bool format_fixed = true;  // false: a format declared under `resources:` wins (must be in the slot's list)
  Extent size{};
  bool size_fixed = true;    // false: a size declared under `resources:` wins
};

// What shape queries see: the resolved parameters, the connected inputs' shapes by slot, the display size.
struct ShapeQuery {
  const ParamSet& params;
  const std::map<std::string, ImageShape>& inputs;
  std::optional<Extent> display;
  bool has_scene = false;
  const optics::DisplayProfile* profile = nullptr;  // the graph's display profile, when it has one
  std::set<std::string> outputs = {};               // the output slots the graph connects
  // The graph names a profile, or has a scene, that failed to load (and said why): a check that needs it must not
  // add "needs a display profile" to that report.
  bool profile_failed = false, scene_failed = false;
  const scene::Scene* scene = nullptr;  // the graph's scene, when it has one
  bool connects(const std::string& slot) const { return outputs.count(slot) != 0; }
  bool lacks_profile() const { return !profile && !profile_failed; }
  bool lacks_scene() const { return !has_scene && !scene_failed; }
};

struct ScratchSpec {
  std::string name;  // unique within the pass; the resource is named "PASS.NAME"
  ImageShape shape;
  // Kept from one frame to the next (a history, such as a smoothed focus distance): never aliased, never
  // discarded. Its content is undefined before the first frame has written it.
  bool persistent = false;
  // > 0: a device-local storage buffer of this many bytes instead of an image (a tile list, dispatch arguments).
  // Buffers are never aliased; steps use them with the buffer uses of graph/access.hpp.
  uint64_t buffer_bytes = 0;
};

struct StepUse {
  std::string binding;  // a slot name or a scratch name
  Use use;
};

struct StepSpec {
  std::string name;
  std::vector<StepUse> uses;
  bool raster = false;  // draws (timed by fence wall clock on lavapipe); otherwise compute (timestamps)
  StepRecordFn record;  // required: records the step (graph/step_functions.hpp)
  StepUpdateFn update;  // optional: the step's own per-frame hook, after the pass's
  // A late step (the distortion with timewarp): when a frame brings FrameInputs::late_head, the steps before it
  // are submitted and finished first, then its hook runs again with the newest pose, then it is submitted.
  bool late = false;
  // A step that only composites layers into this output slot (PassSchema::layers): left out when every pass that
  // reads the slot's image reads the layers instead.
  std::string composites;
  StepFloorFn floor_bytes;  // optional: this step's floor, in place of PassSchema::floor_bytes
};

// What a floor estimate sees (PassSchema::floor_bytes): the pass's parameters, the step, and for any of its slots or
// scratch images by name its pixel count and the bytes of one whole read or write of it (0 for one it lacks).
struct FloorQuery {
  const ParamSet& params;
  const std::string& step;
  std::function<uint64_t(const std::string& slot)> pixels, bytes;
};

struct PassSchema {
  std::string type;
  std::string summary;
  PassKind kind = PassKind::compute;
  std::vector<SlotSpec> inputs, outputs;
  std::vector<ParamSpec> params;
  bool side_effect = false;  // never culled (a readback, a present)

  std::function<OutputShape(const ShapeQuery&, const std::string& slot)> output_shape;
  std::function<std::vector<ScratchSpec>(const ShapeQuery&)> scratch;  // optional
  std::function<std::vector<StepSpec>(const ShapeQuery&)> steps;       // optional: one step using every slot,
  StepRecordFn record;                                                  // ... recorded by this
  // Optional: the scratch images, finest first, that an output slot is composited from (a foveated layer set), for
  // readers whose slot says reads_layers; empty for a slot that is not layered.
  std::function<std::vector<std::string>(const ShapeQuery&, const std::string& slot)> layers;
  bool internal = false;  // inserted by the compiler only (the conversion into an imported image), never in a file
  // Optional, for `vrgraph bench`: the fewest bytes a step must read plus write (every texel it has to read or write,
  // touched once), so a copy of an rgba16f image is 16 per pixel. 0: no estimate (raster work, or a cost set by the
  // content, such as the taps of a blur disc).
  StepFloorFn floor_bytes;  // steps with a floor of their own (StepSpec::floor_bytes) use that instead
  // Cross-parameter checks; each returned string is an error at the pass.
  std::function<std::vector<std::string>(const ShapeQuery&)> check;  // optional
  // Choices the pass made from its parameters that a user may want told (Plan::notes, printed by `vrgraph check`),
  // each without the pass's name, which is put before it.
  std::function<std::vector<std::string>(const ShapeQuery&)> notes;  // optional

  const SlotSpec* find_input(const std::string& slot) const;
  const SlotSpec* find_output(const std::string& slot) const;
  const ParamSpec* find_param(const std::string& name) const;
};

struct PassType {
  PassSchema schema;
  std::function<std::unique_ptr<PassKernel>()> make_kernel;  // empty in GPU-free tests
};

class PassRegistry {
 public:
  void add(PassType type);
  const PassType* find(const std::string& type) const;
  std::vector<std::string> type_names() const;
  const std::vector<PassType>& all() const { return types_; }

 private:
  std::vector<PassType> types_;
};

}  // namespace vrg::graph
