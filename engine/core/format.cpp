#include "core/format.hpp"

#include <array>

namespace vrg {
namespace {
struct FormatInfo {
  Format format;
  std::string_view name;
  int bytes;
  int channels;
  bool depth;
  bool graph;  // a graph file may name it
  bool srgb;
};
constexpr std::array<FormatInfo, 8> kFormats{{
    {Format::rgba8, "rgba8", 4, 4, false, true, false},
    {Format::rgba16f, "rgba16f", 8, 4, false, true, false},
    {Format::rgba32f, "rgba32f", 16, 4, false, true, false},
    {Format::r32f, "r32f", 4, 1, false, true, false},
    {Format::d32, "d32", 4, 1, true, true, false},
    {Format::bgra8, "bgra8", 4, 4, false, false, false},
    {Format::bgra8_srgb, "bgra8_srgb", 4, 4, false, false, true},
    {Format::rgba8_srgb, "rgba8_srgb", 4, 4, false, false, true},
}};
const FormatInfo& info(Format f) { return kFormats[size_t(f)]; }
}  // namespace

std::string_view format_name(Format f) { return info(f).name; }
int format_bytes_per_pixel(Format f) { return info(f).bytes; }
int format_channels(Format f) { return info(f).channels; }
bool format_is_depth(Format f) { return info(f).depth; }
bool format_is_graph(Format f) { return info(f).graph; }
bool format_is_srgb(Format f) { return info(f).srgb; }

std::optional<Format> parse_import_format(std::string_view name) {
  for (const FormatInfo& i : kFormats)
    if (i.name == name) return i.format;
  return std::nullopt;
}

std::optional<Format> parse_format(std::string_view name) {
  const auto f = parse_import_format(name);
  if (f && format_is_graph(*f)) return f;
  return std::nullopt;
}

std::vector<std::string> format_names() {
  std::vector<std::string> out;
  for (const FormatInfo& i : kFormats)
    if (i.graph) out.emplace_back(i.name);
  return out;
}

std::string extent_string(Extent e) { return std::to_string(e.width) + "x" + std::to_string(e.height); }

}  // namespace vrg
