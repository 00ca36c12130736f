// Little-endian fields of HID reports (docs/tracking.md, report layouts): every multi-byte field of a Rift report
// except the packed vectors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace vrg::tracking {

inline uint16_t read_u16(std::span<const uint8_t> b, size_t at) { return uint16_t(b[at] | (b[at + 1] << 8)); }
inline int16_t read_i16(std::span<const uint8_t> b, size_t at) { return int16_t(read_u16(b, at)); }
inline uint32_t read_u32(std::span<const uint8_t> b, size_t at) {
  return uint32_t(read_u16(b, at)) | (uint32_t(read_u16(b, at + 2)) << 16);
}

}  // namespace vrg::tracking
