// OpenEXR input and output (docs/design.md, command-line contract): graph inputs are read from EXR, outputs written as
// half RGBA or float Z. Every problem with an input file is a vrg::InputError naming the file (exit status 2);
// OpenEXR's own exceptions never leave this module.
#pragma once

#include <string>
#include <vector>

#include "core/format.hpp"
#include "io/image.hpp"

namespace vrg::io {

struct ExrInfo {
  Extent size;                        // of the data window
  std::vector<std::string> channels;  // R, G, B, A, Z first where present, then the rest in file order
};

// Reads the header only.
ExrInfo read_exr_info(const std::string& path);

// Channels R, G, B and, where present, A (missing A reads as 1.0) into a 4-channel image. Any stored pixel type is
// converted to float. Missing R, G or B is an InputError.
ImageF read_exr_rgba(const std::string& path);

// Channel Z (float or half) into a 1-channel image, bit-exact for float. Missing Z is an InputError.
ImageF read_exr_depth(const std::string& path);

// 4 channels -> half R, G, B, A; 1 channel -> float Z. Written atomically (io/atomic_file.hpp); failures throw
// vrg::RuntimeFailure.
void write_exr(const std::string& path, const ImageF& img);
// The bytes write_exr writes, for an io::OutputBatch; `path` is only named in messages.
std::string encode_exr(const std::string& path, const ImageF& img);

}  // namespace vrg::io
