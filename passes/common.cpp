#include "passes/common.hpp"

namespace vrg::passes {

const std::vector<Format>& color_formats() {
  static const std::vector<Format> f{Format::rgba8, Format::rgba16f, Format::rgba32f, Format::r32f};
  return f;
}

std::string shader_for(const std::string& base, Format f) { return base + "_" + std::string(format_name(f)); }

Format float_format(Format f) { return format_channels(f) == 1 ? Format::r32f : Format::rgba32f; }

graph::OutputShape like_input(const graph::ShapeQuery& q, const std::string& slot, bool format_fixed) {
  const graph::ImageShape& in = q.inputs.at(slot);
  return {in.format, format_fixed, in.size, true};
}

}  // namespace vrg::passes
