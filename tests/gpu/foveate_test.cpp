// The foveate post-process pass on lavapipe with validation: the fovea is the input bit for bit, a constant image
// stays constant, and the periphery is low-passed.
#include <catch2/catch.hpp>

#include <cmath>

#include "../support/reference.hpp"
#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "graph/params.hpp"
#include "optics/profile.hpp"
#include "passes/foveated_raster/layers.hpp"

using namespace vrg;

namespace {

constexpr uint32_t W = 768, H = 432;
const std::vector<std::string> kDisplay{"display.resolution=[768,432]"};

std::string foveate_graph(const std::string& kernel) {
  return "vrgraph: 1\ndisplay: guenter_1080p_590mm\ninputs: {frame: {format: rgba16f}}\npasses:\n"
         "  - {name: f, type: foveate, in: {src: frame}, out: {dst: out}, params: {m: 0.05, kernel: " + kernel +
         ", blend_px: 8}}\noutputs: [out]\n";
}

optics::LayerPlan fovea_square() {
  Diagnostics d;
  auto profile = optics::load_profile("guenter_1080p_590mm", graph::default_config_dirs(),
                                      {{"resolution", YAML::Load("[768, 432]"), {}}}, d);
  REQUIRE(profile);
  graph::ParamSet p;
  p.set("m", 0.05);
  p.set("w0", 1.0 / 48.0);
  p.set("layers", 3LL);
  p.set("scheme", std::string("guenter"));
  const optics::FoveationPlan plan = passes::foveated_layers(p, *profile, Extent{W, H});
  REQUIRE(plan.layers.size() == 3);
  return plan.layers[0];
}

}  // namespace

TEST_CASE("foveate passes the fovea through bit for bit and low-passes the periphery") {
  for (const std::string kernel : {"gaussian", "ee267"}) {
    const io::ImageF in = test::random_image(W, H, 4, 31);
    const io::ImageF out = test::run_graph(foveate_graph(kernel), {{"frame", in}}, 1, kDisplay).at("out");
    const optics::LayerPlan f = fovea_square();
    size_t exact = 0, total = 0;
    for (int y = f.y0 + 9; y < f.y1 - 9; ++y)
      for (int x = f.x0 + 9; x < f.x1 - 9; ++x)
        for (int c = 0; c < 4; ++c) {
          ++total;
          exact += out.at(uint32_t(x), uint32_t(y), c) == in.at(uint32_t(x), uint32_t(y), c);
        }
    INFO(kernel << ": " << exact << " of " << total << " fovea values identical");
    REQUIRE(total > 10000);
    CHECK(exact == total);
    // White noise has variance 1/12 per channel; a low-passed periphery has much less.
    double mean = 0, sq = 0;
    size_t n = 0;
    for (uint32_t y = 0; y < 40; ++y)
      for (uint32_t x = 0; x < 40; ++x) {
        const double v = out.at(x, y, 0);
        mean += v;
        sq += v * v;
        ++n;
      }
    mean /= double(n);
    const double var = sq / double(n) - mean * mean;
    INFO(kernel << ": corner variance " << var << " against 1/12 for the input");
    CHECK(var < 0.25 / 12);
    CHECK(std::fabs(mean - 0.5) < 0.05);
  }
}

TEST_CASE("foveate keeps a constant image constant") {
  const io::ImageF in = io::ImageF::filled(W, H, 4, 0.625f);
  const io::ImageF out = test::run_graph(foveate_graph("gaussian"), {{"frame", in}}, 1, kDisplay).at("out");
  double worst = 0;
  size_t at = 0;
  for (size_t i = 0; i < out.data.size(); ++i)
    if (std::fabs(double(out.data[i]) - 0.625) > worst) worst = std::fabs(double(out.data[i]) - 0.625), at = i;
  INFO("max deviation " << worst << " at pixel " << (at / 4) % W << ", " << (at / 4) / W << " channel " << at % 4);
  // The layer chain stores to rgba16f twice (after each blur direction) before the final store, and lavapipe's
  // float-to-half store rounds toward zero: a weight sum a few float ulps under 1 can cost one half ulp per store.
  // A value exact in half (1.0, 0.625 · 2^k with sum slightly above 1) comes back unchanged; measured: 0.625 -> 2 ulps.
  CHECK(worst <= 2 * test::half_ulp(0.625));
}
