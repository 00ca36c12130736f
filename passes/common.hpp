// Helpers shared by the pass folders.
#pragma once

#include <string>
#include <vector>

#include "core/format.hpp"
#include "graph/pass_schema.hpp"

namespace vrg::passes {

// Formats a compute shader can read and write as a storage image.
const std::vector<Format>& color_formats();
// The four-channel ones: rgba8, rgba16f, rgba32f.
const std::vector<Format>& rgba_formats();

// The shader variant that reads `f`, e.g. shader_for("copy", rgba16f) = "copy_rgba16f".
std::string shader_for(const std::string& base, Format f);

// The float format a pass accumulates in for a source of format f (rgba32f, or r32f for one channel).
Format float_format(Format f);

// Output shaped like the input `slot`: same size; format as the input unless a declared one is given.
graph::OutputShape like_input(const graph::ShapeQuery& q, const std::string& slot, bool format_fixed = false);

// For a pass's check: the images on slots a and b must have one format ("the left and right images ...").
std::vector<std::string> same_format(const graph::ShapeQuery& q, const std::string& a, const std::string& b);

inline uint32_t groups(uint32_t items, uint32_t per_group) { return (items + per_group - 1) / per_group; }
// The workgroups a dispatch may count along x on any device (maxComputeWorkGroupCount's least value).
inline constexpr uint32_t kMaxGroupsX = 65535;

}  // namespace vrg::passes
