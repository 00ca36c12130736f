// 8-bit PNG previews (docs/design.md, command-line contract: `--output NAME=FILE.png`). Lossy by design: for looking at,
// not for comparing; the EXR writer is the exact path.
#pragma once

#include <cstdint>
#include <string>

#include "io/image.hpp"

namespace vrg::io {

// 4 channels: linear RGB -> sRGB-encoded 8-bit (exact piecewise sRGB OETF, clamped to [0,1], rounded to nearest);
// alpha stored linearly. NaN counts as 0.
// 1 channel (depth): gray, the finite minimum -> 255 and the finite maximum -> 0 (near is bright), linear in between;
// non-finite values -> 0. A constant image is all 255.
// Written atomically (io/atomic_file.hpp); failures throw vrg::RuntimeFailure.
void write_png(const std::string& path, const ImageF& img);
// The bytes write_png writes, for an io::OutputBatch; `path` is only named in messages.
std::string encode_png(const std::string& path, const ImageF& img);

// The 8-bit sRGB code for a linear value, as write_png stores it. Exposed so callers and tests share one definition.
uint8_t linear_to_srgb8(float linear);
// The linear value of an 8-bit sRGB code (the inverse transfer function); linear_to_srgb8 maps it back to `code`.
float srgb8_to_linear(uint8_t code);

}  // namespace vrg::io
