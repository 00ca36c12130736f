// Conversion between CPU float images and the packed texels of each graph format (upload and readback).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/format.hpp"
#include "io/image.hpp"

namespace vrg::io {

// Packs `img` (4 channels for color formats, 1 for r32f and d32) into tightly packed texels of `format`:
// rgba8 is UNORM (clamped, rounded to nearest), rgba16f is IEEE half (round to nearest even).
std::vector<uint8_t> pack_pixels(const ImageF& img, Format format);
// The inverse, from `bytes` (a mapped readback buffer, say) without copying them first.
ImageF unpack_pixels(std::span<const uint8_t> bytes, Format format, Extent size);

}  // namespace vrg::io
