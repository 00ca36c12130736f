#include "io/png.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

// Header-only stb_image_write (docs/design.md, dependencies: libstb-dev). STATIC keeps its symbols private to this file,
// so another file of the program defining the implementation as well cannot clash with this one.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include "core/diagnostics.hpp"
#include "io/atomic_file.hpp"

namespace vrg::io {

namespace {

// NaN and -Inf fail `v > 0`, so they map to 0 along with negatives.
double clamp01(double v) { return v > 0.0 ? std::min(v, 1.0) : 0.0; }

uint8_t to8(double unit) { return uint8_t(std::lround(clamp01(unit) * 255.0)); }

std::vector<uint8_t> encode_rgba(const ImageF& img) {
  std::vector<uint8_t> px(img.data.size());
  for (size_t i = 0; i < img.data.size(); i += 4) {
    for (size_t c = 0; c < 3; ++c) px[i + c] = linear_to_srgb8(img.data[i + c]);
    px[i + 3] = to8(img.data[i + 3]);  // alpha is coverage, not light: no transfer curve
  }
  return px;
}

std::vector<uint8_t> encode_depth(const ImageF& img) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (float v : img.data) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, double(v));
    hi = std::max(hi, double(v));
  }
  std::vector<uint8_t> px(img.data.size(), 0);
  const double range = hi - lo;
  for (size_t i = 0; i < img.data.size(); ++i) {
    const double v = img.data[i];
    if (!std::isfinite(v)) continue;                        // no depth (cleared to Inf, or NaN): black
    px[i] = range > 0.0 ? to8((hi - v) / range) : uint8_t(255);  // constant depth: everything is "near"
  }
  return px;
}

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

}  // namespace

float srgb8_to_linear(uint8_t code) {
  const double v = code / 255.0;
  return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

uint8_t linear_to_srgb8(float linear) {
  // IEC 61966-2-1 piecewise OETF, in double so the 8-bit rounding is decided by the formula, not float error.
  const double v = clamp01(linear);
  const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return to8(encoded);
}

std::string encode_png(const std::string& path, const ImageF& img) {
  if (!img.consistent()) throw std::logic_error("write_png: image data does not match its size and channels");
  if (img.width == 0 || img.height == 0)
    throw RuntimeFailure("cannot write '" + path + "': the image is empty (" + extent_string(img.extent()) + ")");
  // stb takes int sizes and a row stride in bytes.
  if (uint64_t(img.width) * uint64_t(img.channels) > uint64_t(std::numeric_limits<int>::max()) ||
      img.height > uint32_t(std::numeric_limits<int>::max()))
    throw RuntimeFailure("cannot write '" + path + "': image too large (" + extent_string(img.extent()) + ")");

  const std::vector<uint8_t> px = img.channels == 4 ? encode_rgba(img) : encode_depth(img);
  // Encode in memory and write the bytes ourselves, so a full disk is reported with its errno (stb's own file
  // writing only says "failed").
  std::string bytes;
  const int stride = int(img.width) * img.channels;
  if (!stbi_write_png_to_func(append_bytes, &bytes, int(img.width), int(img.height), img.channels, px.data(),
                              stride))
    throw RuntimeFailure("cannot write '" + path + "': PNG encoding failed (out of memory)");
  return bytes;
}

void write_png(const std::string& path, const ImageF& img) { write_bytes_atomically(path, encode_png(path, img)); }

}  // namespace vrg::io
