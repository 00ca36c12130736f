// Draws the scene for one camera into given attachments: the drawing shared by `raster` (one eye) and
// `foveated_raster` (one renderer per layer, each with its own sub-frustum and culling).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "gpu/graphics_pipeline.hpp"
#include "gpu/resources.hpp"
#include "passes/raster/camera.hpp"
#include "scene/scene.hpp"

namespace vrg::passes {

class SceneRenderer {
 public:
  // Builds the meshes of the objects inside the camera's frustum (tessellation per object when the scene asks for
  // auto), a uniform buffer and the pipeline.
  SceneRenderer(gpu::Context& ctx, const scene::Scene& scene, const EyeCamera& camera, Extent size, bool view_depth,
                const std::string& name);
  void update(long long frame);
  void record(VkCommandBuffer cmd, const gpu::Image& color, const gpu::Image& depth, const gpu::Image* view_depth) const;
  size_t drawn_objects() const { return draws_.size(); }

 private:
  struct Draw {
    int object;
    uint32_t first_index, index_count;
    int32_t vertex_offset;
  };
  void build_geometry(gpu::Context& ctx, const std::string& name);

  scene::Scene scene_;
  EyeCamera cam_;
  Extent size_;
  bool view_depth_;
  std::vector<Draw> draws_;
  std::optional<gpu::Buffer> vertices_, indices_, uniforms_;
  std::optional<gpu::GraphicsPipeline> pipeline_;
};

}  // namespace vrg::passes
