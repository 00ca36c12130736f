#include "passes/common.hpp"

namespace vrg::passes {

const std::vector<Format>& color_formats() {
  static const std::vector<Format> f{Format::rgba8, Format::rgba16f, Format::rgba32f, Format::r32f};
  return f;
}

const std::vector<Format>& rgba_formats() {
  static const std::vector<Format> f{Format::rgba8, Format::rgba16f, Format::rgba32f};
  return f;
}

std::string shader_for(const std::string& base, Format f) { return base + "_" + std::string(format_name(f)); }

Format float_format(Format f) { return format_channels(f) == 1 ? Format::r32f : Format::rgba32f; }

graph::OutputShape like_input(const graph::ShapeQuery& q, const std::string& slot, bool format_fixed) {
  const graph::ImageShape& in = q.inputs.at(slot);
  return {in.format, format_fixed, in.size, true};
}

std::vector<std::string> same_format(const graph::ShapeQuery& q, const std::string& a, const std::string& b) {
  if (!q.inputs.count(a) || !q.inputs.count(b) || q.inputs.at(a).format == q.inputs.at(b).format) return {};
  return {"the " + a + " and " + b + " images must have one format, got " +
          std::string(format_name(q.inputs.at(a).format)) + " and " + std::string(format_name(q.inputs.at(b).format))};
}

}  // namespace vrg::passes
