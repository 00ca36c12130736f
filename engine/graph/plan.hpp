// The compiled graph: what runs, in which order, on which images, in which memory, behind which barriers.
// Produced without a GPU (tests/unit checks it); the executor allocates and records exactly this.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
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

struct PassType;

// imported: a graph output written into an image the caller owns and hands in each frame (a swapchain image).
enum class ResourceKind { input, transient, output, scratch, history, imported };
std::string_view resource_kind_name(ResourceKind k);

struct PlannedResource {
  std::string name;
  ResourceKind kind = ResourceKind::transient;
  Format format = Format::rgba16f;
  Extent size{};
  std::string size_source;  // how the size was found: "declared [512, 512]", "like frame x0.5", "from pass 'blur'"
  SourceLoc loc;
  int producer = -1;            // index into Plan::passes; -1 for inputs
  std::vector<int> consumers;   // indices into Plan::passes
  int first_step = -1, last_step = -1;
  int block = -1;               // index into Plan::blocks for transient and scratch images; -1 for external ones
  uint64_t bytes = 0;           // width * height * bytes per pixel (the executor uses the device's real size)
  bool buffer = false;          // a storage buffer of `bytes` (format and size unused), not an image
  unsigned use_mask = 0;        // bit (1 << Use) for each way it is used
  // Every reader reads the layers this image would be composited from (PassSchema::layers), finest first, so it is
  // never made: no step writes or reads it and it has no memory. Its format and size are still the composite's.
  std::vector<int> layers;
  bool layered() const { return !layers.empty(); }
  bool uses(Use u) const { return use_mask & (1u << unsigned(u)); }
  // Own memory, never aliased: inputs, outputs, histories (kept across frames) and buffers. Imported images have
  // the caller's memory.
  bool external() const {
    return buffer || kind == ResourceKind::input || kind == ResourceKind::output || kind == ResourceKind::history ||
           kind == ResourceKind::imported;
  }
};

struct Barrier {
  int resource = -1;
  Layout old_layout = Layout::undefined, new_layout = Layout::undefined;
  unsigned src_stages = 0, src_access = 0, dst_stages = 0, dst_access = 0;
};
std::string barrier_string(const Barrier& b, const std::vector<PlannedResource>& resources);

struct StepResourceUse {
  int resource;
  Use use;
};

struct PlannedStep {
  int pass = -1;
  std::string name;
  bool raster = false;
  std::vector<StepResourceUse> uses;
  std::vector<Barrier> barriers;  // recorded before the step
  StepRecordFn record;            // from the pass's schema
  StepUpdateFn update;            // optional per-frame hook
  bool late = false;              // StepSpec::late
  StepFloorFn floor_bytes;        // StepSpec::floor_bytes (else the pass schema's)
};

struct PlannedPass {
  std::string name;
  std::string type;
  const PassType* pass_type = nullptr;
  ParamSet params;
  SourceLoc loc;
  std::map<std::string, int> inputs, outputs, scratch;  // slot or scratch name -> resource index
  int first_step = 0, step_count = 0;
  std::string inserted_because;  // a pass the compiler inserted (the conversion into an imported image): why
};

struct CulledPass {
  std::string name;
  std::string type;
  SourceLoc loc;
  std::string reason;
};

// Usage an imported image was created with (what the last pass may do to it directly).
enum ImportUsageBits : unsigned {
  import_storage = 1,
  import_color_attachment = 2,
  import_sampled = 4,
  import_transfer_src = 8,
  import_transfer_dst = 16,
};
std::string import_usage_string(unsigned usage);

// A graph output bound to images the caller owns (docs/live.md, "Imported images").
struct ImportDesc {
  Format format = Format::rgba16f;
  unsigned usage = import_color_attachment | import_transfer_dst;
  Layout arrive = Layout::undefined;  // each frame's image arrives in this layout (undefined: content discarded)
  Layout leave = Layout::general;     // and is left in this one (present_src for a swapchain image)
  // A different image each frame (a swapchain's): the pass descriptors are written once, so such an output is
  // always written by the inserted conversion step, which renders into the frame's image.
  bool rotating = false;
};

struct PlannedImport {
  std::string output;
  int resource = -1;       // the imported image
  ImportDesc desc;
  int converted_by = -1;   // the inserted conversion pass, or -1 when the producing pass writes it directly
  std::string reason;      // why a conversion was needed
  // The stages of its first use (access.hpp bits), where its first barrier starts: the caller's semaphore (a
  // swapchain's acquire) is waited for there, so what comes before it in the frame need not wait.
  unsigned arrival_stages = 0;
};

struct MemoryBlock {
  uint64_t bytes = 0;
  std::vector<int> resources;
};

struct Plan {
  std::string graph_path;
  std::optional<Extent> display;                                // per-eye resolution of the display profile
  std::shared_ptr<const optics::DisplayProfile> display_profile;  // the graph's `display:` (raster passes need it)
  std::shared_ptr<const scene::Scene> scene;                      // the graph's `scene:`
  std::vector<PlannedResource> resources;
  std::vector<PlannedPass> passes;  // execution order
  std::vector<PlannedStep> steps;   // one frame, in order
  std::vector<CulledPass> culled;
  std::vector<MemoryBlock> blocks;  // transient memory; images with disjoint lifetimes share a block
  uint64_t transient_bytes_unaliased = 0;
  uint64_t transient_bytes_aliased = 0;
  std::vector<Barrier> upload_barriers;    // before inputs are uploaded (to the copy destination layout)
  std::vector<Barrier> setup_barriers;     // after inputs are uploaded, before the first frame
  std::vector<Barrier> readback_barriers;  // after the last frame, before outputs are read back
  // Imported images: at the end of each frame, into the layout the caller wants them in.
  std::vector<PlannedImport> imports;
  std::vector<Barrier> frame_end_barriers;
  // Outputs read back at the end of every frame (`vrgraph run --every-frame`): these barriers precede the copies,
  // and each frame's first use of an output then waits for that copy.
  bool readback_every_frame = false;
  std::vector<Barrier> frame_readback_barriers;
  std::vector<std::string> outputs;        // graph outputs, as listed
  std::vector<std::string> notes;          // assumptions the plan rests on (for example an assumed input size)

  int find_resource(const std::string& name) const;
  int find_pass(const std::string& name) const;
};

struct CompileOptions {
  std::map<std::string, Extent> input_sizes;  // from the files bound with --input
  std::optional<Extent> display;              // the display profile's (per-eye) resolution
  std::shared_ptr<const optics::DisplayProfile> display_profile;
  std::shared_ptr<const scene::Scene> scene;
  Extent assumed_input_size{1920, 1080};      // for inputs whose size is not known yet (check without --input)
  std::map<std::string, ImportDesc> imports;   // graph outputs written into the caller's images
  bool readback_every_frame = false;           // outputs copied out at the end of every frame
  // The profile or scene the graph names failed to load (graph_context reported why): passes that need it do not
  // repeat that they have none.
  bool display_failed = false, scene_failed = false;
};

}  // namespace vrg::graph
