#include "shaders/spirv.hpp"

#include <stdexcept>
#include <string>

namespace vrg::shaders {

std::span<const uint32_t> spirv(std::string_view name) {
  const auto& table = spirv_table();
  auto it = table.find(name);
  if (it == table.end()) throw std::logic_error("no shader named '" + std::string(name) + "' was built");
  return it->second;
}

}  // namespace vrg::shaders
