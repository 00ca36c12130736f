// How far one image is from another: the error figures the speed/accuracy tools report (vrgraph tradeoff,
// foveabench), in one place.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "io/image.hpp"

namespace vrg::io {

struct ImageError {
  double max_abs = 0, mean_abs = 0;
  double psnr_db = 0;  // peak 1; +inf for identical images
  size_t values = 0;   // how many values were compared
};

// Over the color channels (an RGBA image's alpha is skipped) of the pixels `include` accepts (every pixel when it
// is empty), on values clamped to [0, 1]. The images must have one size and channel count. With no values
// compared, mean_abs and psnr_db are NaN.
ImageError image_error(const ImageF& a, const ImageF& b, const std::function<bool(uint32_t, uint32_t)>& include = {});

}  // namespace vrg::io
