#include "io/image.hpp"

#include <algorithm>
#include <cmath>

#include "core/out_of_memory.hpp"
#include "core/text.hpp"

namespace vrg::io {

ImageF ImageF::filled(uint32_t width, uint32_t height, int channels, float fill) {
  ImageF img;
  img.width = width;
  img.height = height;
  img.channels = channels;
  const size_t values = size_t(width) * height * size_t(channels);
  with_memory_context("for a " + extent_string(img.extent()) + " image of " + std::to_string(channels) +
                          " float channels (" + human_bytes(values * sizeof(float)) + ")",
                      [&] { img.data.assign(values, fill); });
  return img;
}

size_t ImageF::nonfinite_count() const {
  return size_t(std::count_if(data.begin(), data.end(), [](float v) { return !std::isfinite(v); }));
}

bool ImageF::consistent() const {
  return (channels == 1 || channels == 4) && data.size() == size_t(width) * height * size_t(channels);
}

}  // namespace vrg::io
