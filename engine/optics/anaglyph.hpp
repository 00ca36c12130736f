// Anaglyph merge matrices (docs/anaglyph.md): out = clamp(M_L·left + M_R·right, 0, 1) in linear RGB, applied
// before any sRGB encoding. Rows are the output R, G, B.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace vrg::optics {

enum class AnaglyphMethod { gray, color, half_color, dubois };

using Matrix3 = std::array<std::array<double, 3>, 3>;  // [row][column]

struct AnaglyphMatrices {
  Matrix3 left, right;
};

AnaglyphMatrices anaglyph_matrices(AnaglyphMethod method);
const std::vector<std::string>& anaglyph_method_names();  // gray, color, half_color, dubois
AnaglyphMethod parse_anaglyph_method(const std::string& name);  // a name from anaglyph_method_names()

}  // namespace vrg::optics
