#include "io/image.hpp"

#include <algorithm>
#include <cmath>

namespace vrg::io {

ImageF ImageF::filled(uint32_t width, uint32_t height, int channels, float fill) {
  ImageF img;
  img.width = width;
  img.height = height;
  img.channels = channels;
  img.data.assign(size_t(width) * height * size_t(channels), fill);
  return img;
}

size_t ImageF::nonfinite_count() const {
  return size_t(std::count_if(data.begin(), data.end(), [](float v) { return !std::isfinite(v); }));
}

bool ImageF::consistent() const {
  return (channels == 1 || channels == 4) && data.size() == size_t(width) * height * size_t(channels);
}

}  // namespace vrg::io
