// The anaglyph pass against docs/anaglyph.md, with the matrices written out again here from that page's
// text (so a typo in engine/optics would fail), on random linear inputs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "gpu_fixture.hpp"

using namespace vrg;

namespace {

using M3 = double[3][3];

struct Method {
  const char* name;
  M3 left, right;
};

const Method kMethods[] = {
    {"gray", {{0.2989, 0.5870, 0.1140}, {0, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {0.2989, 0.5870, 0.1140}, {0.2989, 0.5870, 0.1140}}},
    {"color", {{1, 0, 0}, {0, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
    {"half_color", {{0.2989, 0.5870, 0.1140}, {0, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
    {"dubois",
     {{0.437, 0.449, 0.164}, {-0.062, -0.062, -0.024}, {-0.048, -0.050, -0.017}},
     {{-0.011, -0.032, -0.007}, {0.377, 0.761, 0.009}, {-0.026, -0.093, 1.234}}},
};

std::string graph(const std::string& method) {
  return "vrgraph: 1\ninputs: {l: {format: rgba32f}, r: {format: rgba32f}}\npasses:\n"
         "  - {name: m, type: anaglyph, in: {left: l, right: r}, out: {dst: out}, params: {method: " + method +
         "}}\noutputs: [out]\n";
}

}  // namespace

TEST_CASE("anaglyph matches the formula of every method on random inputs") {
  const io::ImageF l = test::random_image(19, 11, 4, 21), r = test::random_image(19, 11, 4, 22);
  for (const Method& m : kMethods) {
    const io::ImageF out = test::run_graph(graph(m.name), {{"l", l}, {"r", r}}).at("out");
    double worst = 0;
    for (uint32_t y = 0; y < l.height; ++y)
      for (uint32_t x = 0; x < l.width; ++x)
        for (int c = 0; c < 3; ++c) {
          double v = 0;
          for (int k = 0; k < 3; ++k) v += m.left[c][k] * l.at(x, y, k) + m.right[c][k] * r.at(x, y, k);
          worst = std::max(worst, std::fabs(std::clamp(v, 0.0, 1.0) - out.at(x, y, c)));
        }
    INFO(m.name << ": max error " << worst);
    CHECK(worst < 1e-6);  // float32 matrix arithmetic on values <= 1
    CHECK(out.at(3, 4, 3) == 1.0f);
  }
}

TEST_CASE("dubois maps white and white to white within 0.002") {
  const io::ImageF white = io::ImageF::filled(4, 4, 4, 1.0f);
  const io::ImageF out = test::run_graph(graph("dubois"), {{"l", white}, {"r", white}}).at("out");
  for (int c = 0; c < 3; ++c) CHECK(std::fabs(out.at(1, 2, c) - 1.0) <= 0.002);
}

TEST_CASE("anaglyph clamps out-of-range results to zero and one") {
  io::ImageF l = io::ImageF::filled(2, 2, 4, 0.0f), r = io::ImageF::filled(2, 2, 4, 0.0f);
  r.at(0, 0, 0) = 1.0f;  // dubois: R row of M_R has negative weights: -0.011 -> clamped to 0
  l.at(1, 0, 2) = 1.0f;
  r.at(1, 0, 2) = 1.0f;  // B = -0.017 + 1.234 = 1.217 -> clamped to 1
  const io::ImageF out = test::run_graph(graph("dubois"), {{"l", l}, {"r", r}}).at("out");
  CHECK(out.at(0, 0, 0) == 0.0f);
  CHECK(out.at(1, 0, 2) == 1.0f);
}
