// Barriers of images that share memory but differ in size (engine/graph/barrier_plan.cpp): each one's discarding
// transition waits for every stage that touches the block, since an image barrier covers its own image only.
#include <catch2/catch.hpp>

#include "fake_passes.hpp"

using namespace vrg;
using namespace vrg::graph;

TEST_CASE("an aliased image's first barrier waits for every user of its block, not only the last") {
  // big is read by a compute pass (soften); small, the raster pass's depth buffer that nothing reads, takes the
  // block next; then tiny reuses it, after a last user that only ran depth tests.
  const std::string g = R"(vrgraph: 1
passes:
  - {name: a, type: source, out: {dst: big}, params: {size: [64, 64]}}
  - {name: soften, type: filter, in: {src: big}, out: {dst: soft}}
  - {name: draw, type: raster, out: {color: drawn, depth: small}}
  - {name: b, type: source, out: {dst: tiny}, params: {size: [8, 8]}}
  - {name: late, type: filter, in: {src: tiny}, out: {dst: tiny_out}}
outputs: [soft, drawn, tiny_out]
)";
  Diagnostics d;
  const auto plan = test::compile_text(g, d);
  INFO(d.format());
  REQUIRE(plan);
  const int big = plan->find_resource("big"), small = plan->find_resource("small"), tiny = plan->find_resource("tiny");
  REQUIRE(plan->resources[size_t(big)].block >= 0);
  REQUIRE(plan->resources[size_t(small)].block == plan->resources[size_t(big)].block);
  REQUIRE(plan->resources[size_t(tiny)].block == plan->resources[size_t(big)].block);
  REQUIRE(plan->resources[size_t(small)].first_step < plan->resources[size_t(tiny)].first_step);
  const PlannedStep& writes_tiny = plan->steps[size_t(plan->resources[size_t(tiny)].first_step)];
  const Barrier* first = nullptr;
  for (const Barrier& b : writes_tiny.barriers)
    if (b.resource == tiny) first = &b;
  REQUIRE(first);
  CHECK(first->old_layout == Layout::undefined);
  // The compute read of big, two users back, is waited for directly.
  CHECK((first->src_stages & stage_compute) != 0);
}
