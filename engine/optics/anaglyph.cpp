#include "optics/anaglyph.hpp"

#include <stdexcept>

namespace vrg::optics {
namespace {

// Luma weights of EE267's gray anaglyph (docs/anaglyph.md): Y = 0.2989 r + 0.5870 g + 0.1140 b.
constexpr std::array<double, 3> kLuma{0.2989, 0.5870, 0.1140};
constexpr std::array<double, 3> kZero{0, 0, 0};

}  // namespace

AnaglyphMatrices anaglyph_matrices(AnaglyphMethod method) {
  switch (method) {
    case AnaglyphMethod::gray:  // R = Y(L), G = B = Y(R)
      return {{kLuma, kZero, kZero}, {kZero, kLuma, kLuma}};
    case AnaglyphMethod::color:  // R = L.r, G = R.g, B = R.b
      return {{{{1, 0, 0}, kZero, kZero}}, {{kZero, {0, 1, 0}, {0, 0, 1}}}};
    case AnaglyphMethod::half_color:  // R = Y(L), G = R.g, B = R.b
      return {{kLuma, kZero, kZero}, {{kZero, {0, 1, 0}, {0, 0, 1}}}};
    case AnaglyphMethod::dubois:  // Dubois 2009 red-cyan least-squares matrices
      return {{{{0.437, 0.449, 0.164}, {-0.062, -0.062, -0.024}, {-0.048, -0.050, -0.017}}},
              {{{-0.011, -0.032, -0.007}, {0.377, 0.761, 0.009}, {-0.026, -0.093, 1.234}}}};
  }
  throw std::logic_error("unknown anaglyph method");
}

const std::vector<std::string>& anaglyph_method_names() {
  static const std::vector<std::string> names{"gray", "color", "half_color", "dubois"};
  return names;
}

AnaglyphMethod parse_anaglyph_method(const std::string& name) {
  const auto& names = anaglyph_method_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return AnaglyphMethod(i);
  throw std::logic_error("unknown anaglyph method '" + name + "'");
}

}  // namespace vrg::optics
