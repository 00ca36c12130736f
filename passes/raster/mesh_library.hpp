// The geometry a drawing pass may need in any frame, built once (docs/live.md: nothing is allocated after the
// first frame): the teapot tessellated at every level its frames can ask for, and the backdrop, in one vertex and
// one index buffer. A frame picks, per object, the range of the level it needs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gpu/resources.hpp"

namespace vrg::passes {

class MeshLibrary {
 public:
  static constexpr double kBackdropHalfSize = 2000;  // mm: the backdrop is 4 m across (scene/scene.hpp)
  struct Range {
    uint32_t first_index = 0, index_count = 0;
    int32_t vertex_offset = 0;
    bool operator==(const Range&) const = default;
  };

  // `levels`: teapot tessellation levels (1..64) to build, in any order, duplicates ignored.
  MeshLibrary(gpu::Context& ctx, std::vector<int> levels, bool backdrop, const std::string& name);

  // The smallest level held that is at least `level` (the largest held when none is): a frame that asks for a
  // level between two held ones draws the finer one, so its edges stay within the target length.
  int level_at_least(int level) const;
  const Range& teapot(int level) const;  // a held level
  const Range& backdrop() const { return backdrop_; }
  const std::vector<int>& levels() const { return levels_; }

  const gpu::Buffer& vertices() const { return *vertices_; }
  const gpu::Buffer& indices() const { return *indices_; }

 private:
  std::vector<int> levels_;  // ascending
  std::vector<Range> ranges_;  // by levels_
  Range backdrop_;
  std::optional<gpu::Buffer> vertices_, indices_;
};

// The levels an automatic tessellation may pick in a moving view: the powers of two from 1 to 64, so a level the
// frame asks for is drawn at most twice as finely as it needs.
std::vector<int> moving_view_levels();

}  // namespace vrg::passes
