// The reference every benchmark compares a pass against: a plain compute copy of an rgba16f image of a given size
// (white noise into another image), run in the same process, frames alternated with what it is compared to, so
// that the machine's drift affects both alike (README, "Performance").
#pragma once

#include "core/format.hpp"
#include "graph/plan.hpp"

namespace vrg::tool {

graph::Plan copy_reference_plan(Extent size);
// The reference plan's copy pass (its timing in a FrameTiming).
inline constexpr const char* kCopyReferencePass = "copy";

}  // namespace vrg::tool
