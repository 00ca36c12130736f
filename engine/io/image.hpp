// A CPU-side image: what the engine reads from input files and hands to the writers after a readback. Floats for
// every format so the writers need one code path; conversion to half or 8 bits happens only at the file boundary.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/format.hpp"

namespace vrg::io {

// Channels interleaved, row-major, top row first (the order both OpenEXR with INCREASING_Y and PNG store rows in,
// so no flip is needed at either boundary).
struct ImageF {
  uint32_t width = 0, height = 0;
  int channels = 4;         // 4 (RGBA) or 1 (depth / single channel)
  std::vector<float> data;  // width * height * channels

  // An image of the given size with every value set to fill.
  static ImageF filled(uint32_t width, uint32_t height, int channels, float fill = 0.0f);

  // Unchecked, like std::vector::operator[]: this sits in per-pixel loops.
  float& at(uint32_t x, uint32_t y, int c) { return data[index(x, y, c)]; }
  float at(uint32_t x, uint32_t y, int c) const { return data[index(x, y, c)]; }

  Extent extent() const { return {width, height}; }
  size_t nonfinite_count() const;  // NaN or Inf values, over all channels

  // True when data holds exactly width * height * channels values and channels is 1 or 4.
  bool consistent() const;

 private:
  size_t index(uint32_t x, uint32_t y, int c) const {
    return (size_t(y) * width + x) * size_t(channels) + size_t(c);
  }
};

}  // namespace vrg::io
