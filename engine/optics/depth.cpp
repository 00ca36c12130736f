#include "optics/depth.hpp"

namespace vrg::optics {

const char* depth_mode_name(DepthMode m) {
  switch (m) {
    case DepthMode::reversed: return "reversed";
    case DepthMode::standard: return "standard";
    case DepthMode::reversed_infinite: return "reversed_infinite";
  }
  return "reversed";
}

const std::vector<std::string>& depth_mode_names() {
  static const std::vector<std::string> names{depth_mode_name(DepthMode::reversed), depth_mode_name(DepthMode::standard),
                                              depth_mode_name(DepthMode::reversed_infinite)};
  return names;
}

std::optional<DepthMode> parse_depth_mode(const std::string& name) {
  for (DepthMode m : {DepthMode::reversed, DepthMode::standard, DepthMode::reversed_infinite})
    if (name == depth_mode_name(m)) return m;
  return std::nullopt;
}

// docs/depth.md, Vulkan depth d in [0, 1] (no 2d - 1 step as in WebGL).
double depth_from_view(double z, double n, double f, DepthMode mode) {
  switch (mode) {
    case DepthMode::standard: return f * (z - n) / (z * (f - n));  // d = f(z - n)/(z(f - n))
    case DepthMode::reversed: return n * (f - z) / (z * (f - n));  // d = n(f - z)/(z(f - n))
    case DepthMode::reversed_infinite: return n / z;               // d = n/z
  }
  return 0;
}

double view_from_depth(double d, double n, double f, DepthMode mode) {
  switch (mode) {
    case DepthMode::standard: return n * f / (f - d * (f - n));  // z = n·f/(f - d(f - n))
    case DepthMode::reversed: return n * f / (n + d * (f - n));  // z = n·f/(n + d(f - n))
    case DepthMode::reversed_infinite: return n / d;             // z = n/d
  }
  return 0;
}

InverseDepth inverse_depth(double n, double f, DepthMode mode) {
  const double span = 1.0 / n - 1.0 / f;
  switch (mode) {
    case DepthMode::standard: return {-span, 1.0 / n};         // 1/z = (f - d(f - n))/(n·f)
    case DepthMode::reversed: return {span, 1.0 / f};          // 1/z = (n + d(f - n))/(n·f)
    case DepthMode::reversed_infinite: return {1.0 / n, 0.0};  // 1/z = d/n
  }
  return {0, 0};
}

}  // namespace vrg::optics
