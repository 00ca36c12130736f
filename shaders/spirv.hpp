// SPIR-V of every shader, compiled from shaders/*.comp at build time.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string_view>

namespace vrg::shaders {

const std::map<std::string_view, std::span<const uint32_t>>& spirv_table();

// The words of a shader by name (for example "gaussian_blocked_x_rgba16f"); throws std::logic_error if unknown.
std::span<const uint32_t> spirv(std::string_view name);

}  // namespace vrg::shaders
