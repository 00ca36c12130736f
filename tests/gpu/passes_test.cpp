// The pattern, convert and copy passes against their formulas, and aliasing in a real chain, on lavapipe.
#include <catch2/catch.hpp>

#include <cmath>

#include "../support/reference.hpp"
#include "gpu_fixture.hpp"

using namespace vrg;

TEST_CASE("pattern: checkerboard cells and grid lines are where the formula puts them") {
  const auto out = test::run_graph(R"(vrgraph: 1
passes:
  - {name: c, type: pattern, out: {dst: check}, params: {kind: checkerboard, size: [40, 24], cell_px: 8}}
  - {name: g, type: pattern, out: {dst: grid}, params: {kind: grid, size: [40, 24], cell_px: 10, line_px: 2}}
outputs: [check, grid]
)");
  const io::ImageF& c = out.at("check");
  const io::ImageF& g = out.at("grid");
  REQUIRE(c.width == 40);
  for (uint32_t y = 0; y < 24; ++y)
    for (uint32_t x = 0; x < 40; ++x) {
      const float expect = ((x / 8 + y / 8) % 2 == 0) ? 1.0f : 0.0f;
      REQUIRE(c.at(x, y, 0) == expect);
      REQUIRE(c.at(x, y, 3) == 1.0f);
      const float line = (x % 10 < 2 || y % 10 < 2) ? 1.0f : 0.0f;
      REQUIRE(g.at(x, y, 1) == line);
    }
}

TEST_CASE("pattern: the gradient maps pixel centres linearly to [0 1]") {
  const auto out = test::run_graph(
      "vrgraph: 1\npasses:\n  - {name: p, type: pattern, out: {dst: g}, params: {kind: gradient, size: [65, 33]}}\n"
      "outputs: [g]\n");
  const io::ImageF& g = out.at("g");
  for (uint32_t y = 0; y < 33; y += 8)
    for (uint32_t x = 0; x < 65; x += 8) {
      const double r = x / 64.0, gg = y / 32.0;
      CHECK(std::fabs(g.at(x, y, 0) - r) <= test::half_ulp(r));
      CHECK(std::fabs(g.at(x, y, 1) - gg) <= test::half_ulp(gg));
      CHECK(std::fabs(g.at(x, y, 2) - 0.5 * (r + gg)) <= test::half_ulp(0.5 * (r + gg)));
    }
}

TEST_CASE("pattern: white noise has the mean and variance of a uniform distribution") {
  const auto out = test::run_graph(
      "vrgraph: 1\nresources: {n: {format: rgba32f}}\npasses:\n"
      "  - {name: p, type: pattern, out: {dst: n}, params: {kind: noise, size: [256, 256], seed: 9}}\noutputs: [n]\n");
  const io::ImageF& n = out.at("n");
  double sum = 0, sq = 0;
  size_t count = 0;
  for (uint32_t y = 0; y < n.height; ++y)
    for (uint32_t x = 0; x < n.width; ++x)
      for (int c = 0; c < 3; ++c) {
        sum += n.at(x, y, c);
        sq += double(n.at(x, y, c)) * n.at(x, y, c);
        ++count;
      }
  const double mean = sum / count, var = sq / count - mean * mean;
  // 196608 samples: the standard error of the mean is sqrt(1/12/196608) = 6.5e-4; allow 5 of them.
  CHECK(std::fabs(mean - 0.5) < 3.3e-3);
  CHECK(std::fabs(var - 1.0 / 12.0) < 2e-3);
}

TEST_CASE("convert rounds to 8-bit UNORM and replicates a single channel") {
  io::ImageF in = io::ImageF::filled(4, 1, 4);
  const float values[] = {0.0f, 0.25f, 0.5f, 1.0f};
  for (uint32_t x = 0; x < 4; ++x)
    for (int c = 0; c < 4; ++c) in.at(x, 0, c) = values[(x + uint32_t(c)) % 4];
  const auto out = test::run_graph(
      "vrgraph: 1\ninputs: {frame: {format: rgba32f}}\npasses:\n"
      "  - {name: c, type: convert, in: {src: frame}, out: {dst: small}}\noutputs: [small]\n",
      {{"frame", in}});
  const io::ImageF& s = out.at("small");
  for (size_t i = 0; i < in.data.size(); ++i) CHECK(s.data[i] == float(std::lround(in.data[i] * 255.0)) / 255.0f);

  io::ImageF depth = io::ImageF::filled(3, 2, 1, 0.375f);
  const auto gray = test::run_graph(
      "vrgraph: 1\ninputs: {z: z}\nresources: {g: {format: rgba32f}}\npasses:\n"
      "  - {name: c, type: convert, in: {src: z}, out: {dst: g}}\noutputs: [g]\n",
      {{"z", depth}});
  const io::ImageF& g = gray.at("g");
  CHECK(g.at(2, 1, 0) == 0.375f);
  CHECK(g.at(2, 1, 2) == 0.375f);
  CHECK(g.at(2, 1, 3) == 1.0f);
}

TEST_CASE("a chain of aliased blurs on the GPU matches blurring step by step on the CPU") {
  const io::ImageF in = test::random_image(24, 16, 4, 2);
  const auto out = test::run_graph(R"(vrgraph: 1
inputs: {frame: {format: rgba32f}}
passes:
  - {name: b1, type: gaussian, in: {src: frame}, out: {dst: x1}, params: {sigma: 1, radius: 2}}
  - {name: b2, type: gaussian, in: {src: x1}, out: {dst: x2}, params: {sigma: 1, radius: 2}}
  - {name: b3, type: gaussian, in: {src: x2}, out: {dst: x3}, params: {sigma: 1, radius: 2}}
outputs: [x3]
)", {{"frame", in}}, 2);
  io::ImageF cur = in;
  for (int i = 0; i < 3; ++i) {
    const auto r = test::reference_gaussian(cur, 1.0, 2);
    for (size_t k = 0; k < r.size(); ++k) cur.data[k] = float(r[k]);
  }
  double worst = 0;
  for (size_t k = 0; k < cur.data.size(); ++k) worst = std::max(worst, double(std::fabs(cur.data[k] - out.at("x3").data[k])));
  CHECK(worst < 3e-6);
}
