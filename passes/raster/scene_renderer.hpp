// Draws the scene for one camera into given attachments: the drawing shared by `raster` (one eye) and
// `foveated_raster` (one renderer per layer, each with its own sub-frustum and culling). Per frame (docs/live.md)
// it takes the frame's camera and render size, culls the objects outside that camera's frustum, picks each
// object's tessellation for that view from a mesh library built once, and writes the frame's uniforms into its
// slot of a uniform ring; the commands of a slot change only when its draw list or size does.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "gpu/compute_kernel.hpp"
#include "gpu/graphics_pipeline.hpp"
#include "gpu/resources.hpp"
#include "gpu/uniform_ring.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/raster/camera.hpp"
#include "passes/raster/mesh_library.hpp"
#include "scene/scene.hpp"

namespace vrg::passes {

// One object to draw: which object's uniforms, and which mesh range.
struct SceneDraw {
  int object = 0;
  MeshLibrary::Range mesh;
  bool operator==(const SceneDraw&) const = default;
};

// The objects a camera sees and the tessellation of each, for a render of `size` (pure CPU, shared with the mesh
// library's level choice): bounding spheres against the camera's frustum, `tessellation: auto` from the view
// distance (scene::auto_tessellation) rounded up to a level the library holds.
struct DrawSelection {
  std::vector<SceneDraw> draws;
  std::vector<int> levels;  // the teapot levels the view asked for before rounding (for building a library)
};
DrawSelection select_draws(const scene::Scene& scene, const EyeCamera& camera, Extent size, const MeshLibrary* meshes);

// The mesh library for the given views of a scene: their levels, and for `tessellation: auto` the levels a moving
// view may pick (moving_view_levels); `more_levels` adds fixed levels (the foveation layers' own).
std::shared_ptr<const MeshLibrary> scene_meshes(gpu::Context& ctx, const scene::Scene& scene,
                                                const std::vector<std::pair<EyeCamera, Extent>>& views,
                                                const std::string& name, const std::vector<int>& more_levels = {});

// The part of a render that is drawn: a rectangle of the attachments, the rest untouched. The viewport stays the
// whole render's, so every pixel drawn is, bit for bit, the pixel of the whole render (the fovea of a layered
// render). Empty: the whole render.
struct RenderArea {
  int32_t x = 0, y = 0;
  uint32_t width = 0, height = 0;
  bool empty() const { return width == 0 || height == 0; }
  bool operator==(const RenderArea&) const = default;
};

// The G-buffer of the deferred path: two rgba32f images of the render's size.
inline constexpr Format kGBufferFormat = Format::rgba32f;

// The names of the images one scene draw writes, in its pass (outputs or scratch images).
struct SceneTargets {
  std::string color, depth;
  std::string view_depth;        // empty: not written
  std::string position, normal;  // the G-buffer, when it shades deferred
};
// Its steps: forward one draw (`draw_name`) into color, depth and view depth; deferred the draw into depth and the
// G-buffer, then the shading (`shade_name`) into color and view depth. The G-buffer's scratch images, deferred.
std::vector<graph::StepSpec> scene_steps(const SceneTargets& t, bool deferred, const std::string& draw_name,
                                         const std::string& shade_name, graph::StepRecordFn draw,
                                         graph::StepRecordFn shade);
std::vector<graph::ScratchSpec> gbuffer_scratch(const SceneTargets& t, bool deferred, Extent size);

class SceneRenderer {
 public:
  SceneRenderer(gpu::Context& ctx, const scene::Scene& scene, std::shared_ptr<const MeshLibrary> meshes,
                optics::DepthMode depth, int slots, bool view_depth, ShadingPath path, const std::string& name);
  // The frame's camera and render size (at most the attachments' size) into slot `slot`; true when what the slot
  // records changed (its draw list, size, area or hole). With an area only that part is drawn, and `cull`, the
  // camera of the part, skips the objects outside it. A hole (clipped to the area) is a part no reader needs (a
  // finer foveation layer covers it, optics::hidden_texels): nothing is drawn or shaded there, and it holds what no
  // reader takes (the clear values forward, zeros deferred).
  bool update(int slot, long long frame, const EyeCamera& camera, Extent size, const RenderArea& area = {},
              const EyeCamera* cull = nullptr, const RenderArea& hole = {});
  // The images it writes, by their names in the pass (`k`'s): once, before any recording.
  void bind(const graph::KernelContext& k, const SceneTargets& targets);
  // The draw; deferred, into the G-buffer, and then the shading step.
  void record(VkCommandBuffer cmd, int slot) const;
  void record_shading(VkCommandBuffer cmd, int slot) const;
  bool deferred() const { return shade_.has_value(); }
  size_t drawn_objects(int slot) const { return recorded_.has(slot) ? recorded_[slot].draws.size() : 0; }
  Extent size(int slot) const { return recorded_.has(slot) ? recorded_[slot].size : Extent{}; }
  uint64_t hole_texels(int slot) const {
    return recorded_.has(slot) ? uint64_t(recorded_[slot].hole.width) * recorded_[slot].hole.height : 0;
  }

 private:
  struct Recorded {
    std::vector<SceneDraw> draws;
    Extent size;
    RenderArea area, hole;
    bool operator==(const Recorded&) const = default;
  };
  scene::Scene scene_;
  std::shared_ptr<const MeshLibrary> meshes_;
  optics::DepthMode depth_;
  float background_view_depth() const;
  double far_mm_;
  bool view_depth_;
  graph::PerSlot<Recorded> recorded_;
  std::optional<gpu::UniformRing> uniforms_;
  std::optional<gpu::GraphicsPipeline> prepass_, pipeline_;
  std::optional<gpu::ComputeKernel> shade_, fill_;
  // The draw's attachments (bind): the color or G-buffer images, the depth.
  const gpu::Image *color0_ = nullptr, *color1_ = nullptr, *depth_image_ = nullptr;
};

}  // namespace vrg::passes
