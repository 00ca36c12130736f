// Image formats of the graph (docs/design.md, the graph file). GPU-free: engine/gpu maps them to VkFormat.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vrg {

// The first five are the graph's (what a graph file may name). The 8-bit BGRA and sRGB ones exist for images the
// caller owns (a swapchain image, docs/live.md): a graph output can be imported as one of them, and the compiler
// inserts the conversion into it.
enum class Format : uint8_t { rgba8, rgba16f, rgba32f, r32f, d32, bgra8, bgra8_srgb, rgba8_srgb };

std::string_view format_name(Format f);
std::optional<Format> parse_format(std::string_view name);  // a graph format
std::vector<std::string> format_names();                    // the graph formats
std::optional<Format> parse_import_format(std::string_view name);  // any format, the import-only ones included
bool format_is_graph(Format f);
bool format_is_srgb(Format f);  // stored sRGB-encoded; the hardware encodes on write

int format_bytes_per_pixel(Format f);
int format_channels(Format f);
bool format_is_depth(Format f);
inline bool format_is_color(Format f) { return !format_is_depth(f); }

// The largest side of any image: maxImageDimension2D of lavapipe and of most GPUs. The graph compiler refuses larger
// images, and the EXR reader refuses them before it allocates.
inline constexpr uint32_t kMaxImageSide = 16384;

struct Extent {
  uint32_t width = 0;
  uint32_t height = 0;
  bool operator==(const Extent&) const = default;
  uint64_t pixels() const { return uint64_t(width) * height; }
};

std::string extent_string(Extent e);  // "1920x1080"

}  // namespace vrg
