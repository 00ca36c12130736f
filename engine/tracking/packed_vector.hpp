// The Rift's packed IMU vectors (docs/tracking.md, packed vectors): three 21-bit two's-complement values in one
// big-endian 64-bit word, the lowest bit unused.
#pragma once

#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

namespace vrg::tracking {

// x from bits 63..43, y from 42..22, z from 21..1.
glm::i32vec3 unpack_vector21(std::span<const uint8_t, 8> bytes);

// Scale of the packed values: 1e-4 m/s² for the accelerometer, 1e-4 rad/s for the gyroscope.
inline constexpr double kPackedUnit = 1e-4;

}  // namespace vrg::tracking
