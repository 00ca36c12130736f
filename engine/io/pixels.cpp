#include "io/pixels.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Imath/half.h>

namespace vrg::io {
namespace {
// The RGBA index whose value byte i of a 4-byte format holds: B and R trade places in the BGRA formats.
size_t bgra_source(Format format, size_t i) {
  if (format != Format::bgra8 && format != Format::bgra8_srgb) return i;
  const size_t c = i % 4;
  return c == 0 ? i + 2 : c == 2 ? i - 2 : i;
}
}  // namespace

std::vector<uint8_t> pack_pixels(const ImageF& img, Format format) {
  const int channels = format_channels(format);
  if (img.channels != channels) throw std::logic_error("pack_pixels: channel count does not match the format");
  const size_t n = size_t(img.width) * img.height * channels;
  std::vector<uint8_t> out(n * (format_bytes_per_pixel(format) / channels));
  switch (format) {
    case Format::rgba8:
    case Format::rgba8_srgb:
    case Format::bgra8:
    case Format::bgra8_srgb:
      // The stored 8-bit values as given (no sRGB coding here); BGRA swaps red and blue.
      for (size_t i = 0; i < n; ++i) {
        const size_t src = bgra_source(format, i);
        const float v = std::isnan(img.data[src]) ? 0.0f : std::clamp(img.data[src], 0.0f, 1.0f);
        out[i] = uint8_t(std::lround(v * 255.0f));
      }
      break;
    case Format::rgba16f:
      for (size_t i = 0; i < n; ++i) {
        const uint16_t bits = half(img.data[i]).bits();
        std::memcpy(&out[2 * i], &bits, 2);
      }
      break;
    case Format::rgba32f:
    case Format::r32f:
    case Format::d32: std::memcpy(out.data(), img.data.data(), n * sizeof(float)); break;
  }
  return out;
}

ImageF unpack_pixels(std::span<const uint8_t> bytes, Format format, Extent size) {
  const int channels = format_channels(format);
  ImageF img = ImageF::filled(size.width, size.height, channels);
  const size_t n = img.data.size();
  if (bytes.size() < size_t(size.width) * size.height * size_t(format_bytes_per_pixel(format)))
    throw std::logic_error("unpack_pixels: " + std::to_string(bytes.size()) + " bytes for a " + std::to_string(size.width) +
                           "x" + std::to_string(size.height) + " image");
  switch (format) {
    case Format::rgba8:
    case Format::rgba8_srgb:
    case Format::bgra8:
    case Format::bgra8_srgb:
      for (size_t i = 0; i < n; ++i) img.data[bgra_source(format, i)] = float(bytes[i]) / 255.0f;
      break;
    case Format::rgba16f:
      for (size_t i = 0; i < n; ++i) {
        half h;
        uint16_t bits;
        std::memcpy(&bits, &bytes[2 * i], 2);
        h.setBits(bits);
        img.data[i] = float(h);
      }
      break;
    case Format::rgba32f:
    case Format::r32f:
    case Format::d32: std::memcpy(img.data.data(), bytes.data(), n * sizeof(float)); break;
  }
  return img;
}

}  // namespace vrg::io
