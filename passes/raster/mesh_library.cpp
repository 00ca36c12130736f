#include "passes/raster/mesh_library.hpp"

#include <algorithm>
#include <stdexcept>

#include <glm/glm.hpp>

#include "scene/mesh.hpp"
#include "scene/teapot.hpp"

namespace vrg::passes {
namespace {

// Two triangles facing +z, counter-clockwise seen from the front.
scene::Mesh backdrop_mesh() {
  scene::Mesh m;
  const float h = float(MeshLibrary::kBackdropHalfSize);
  m.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

}  // namespace

std::vector<int> moving_view_levels() { return {1, 2, 4, 8, 16, 32, 64}; }

MeshLibrary::MeshLibrary(gpu::Context& ctx, std::vector<int> levels, bool backdrop, const std::string& name) {
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  levels_ = levels;
  std::vector<glm::vec3> vertex_data;  // position, normal interleaved
  std::vector<uint32_t> index_data;
  auto add = [&](const scene::Mesh& m) {
    const Range r{uint32_t(index_data.size()), uint32_t(m.indices.size()), int32_t(vertex_data.size() / 2)};
    for (size_t v = 0; v < m.positions.size(); ++v) {
      vertex_data.push_back(m.positions[v]);
      vertex_data.push_back(m.normals[v]);
    }
    index_data.insert(index_data.end(), m.indices.begin(), m.indices.end());
    return r;
  };
  for (int level : levels_) ranges_.push_back(add(scene::tessellate_teapot(level)));
  if (backdrop) backdrop_ = add(backdrop_mesh());
  // Vulkan buffers cannot be empty: a library with nothing in it still holds one (unused) vertex and index.
  if (vertex_data.empty()) vertex_data.assign(2, glm::vec3(0));
  if (index_data.empty()) index_data.assign(1, 0u);
  vertices_ = gpu::Buffer::with_data(ctx, vertex_data.data(), vertex_data.size() * sizeof(glm::vec3),
                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, name + ": teapot vertices");
  indices_ = gpu::Buffer::with_data(ctx, index_data.data(), index_data.size() * sizeof(uint32_t),
                                    VK_BUFFER_USAGE_INDEX_BUFFER_BIT, name + ": teapot indices");
}

int MeshLibrary::level_at_least(int level) const {
  for (int l : levels_)
    if (l >= level) return l;
  return levels_.empty() ? level : levels_.back();
}

const MeshLibrary::Range& MeshLibrary::teapot(int level) const {
  for (size_t i = 0; i < levels_.size(); ++i)
    if (levels_[i] == level) return ranges_[i];
  throw std::logic_error("teapot level " + std::to_string(level) + " is not in the mesh library");
}

}  // namespace vrg::passes
