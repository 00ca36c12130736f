// The limits of what a graph may ask for. Each one is far above any real graph, and exists so that a mistaken or
// hostile file gets an error (exit status 2) instead of an allocation without bound or a device that refuses later.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vrg::graph {

inline constexpr uint32_t kMaxImageDimension = 16384;  // maxImageDimension2D of lavapipe and of most GPUs
inline constexpr size_t kMaxPasses = 1000;
inline constexpr size_t kMaxDeclared = 1000;           // inputs, resources and outputs, each
inline constexpr size_t kMaxNameLength = 64;

}  // namespace vrg::graph
