// The limits of what a graph may ask for. Each one is far above any real graph, and exists so that a mistaken or
// hostile file gets an error (exit status 2) instead of an allocation without bound or a device that refuses later.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/format.hpp"

namespace vrg::graph {

inline constexpr uint32_t kMaxImageDimension = kMaxImageSide;  // core/format.hpp
inline constexpr size_t kMaxPasses = 1000;
inline constexpr size_t kMaxDeclared = 1000;           // inputs, resources and outputs, each
// A pass's bindings in `in`, in `out`, and its parameters, each: a YAML alias repeats one mapping in every pass, so
// the total is bounded only through each pass's.
inline constexpr size_t kMaxPassEntries = 256;
inline constexpr size_t kMaxNameLength = 64;

}  // namespace vrg::graph
