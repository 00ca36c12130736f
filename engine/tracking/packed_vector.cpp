#include "tracking/packed_vector.hpp"

namespace vrg::tracking {

glm::i32vec3 unpack_vector21(std::span<const uint8_t, 8> bytes) {
  uint64_t word = 0;
  for (uint8_t b : bytes) word = (word << 8) | b;
  // Shifting the field to the top, then arithmetically back down, extends its sign (C++20 defines both shifts).
  const auto field = [word](int left) { return int32_t(int64_t(word << left) >> 43); };
  return {field(0), field(21), field(42)};
}

}  // namespace vrg::tracking
