// The gaussian pass against a double-precision CPU reference (tests/support/reference.hpp), on lavapipe with
// validation. Tolerances: rgba32f within 2e-6 absolute (float accumulation of at most 2·4095+1 taps of values <= 1);
// rgba16f within one half ulp of the reference plus that float error (the pass accumulates in float32 and rounds
// once, on the final store, so the error is at most half an ulp; one ulp leaves room for ties).
#include <catch2/catch.hpp>

#include <cmath>

#include "../support/reference.hpp"
#include "gpu_fixture.hpp"

using namespace vrg;

namespace {

std::string blur_graph(const std::string& format, double sigma, int radius) {
  return "vrgraph: 1\ninputs: {frame: {format: " + format + "}}\npasses:\n"
         "  - {name: blur, type: gaussian, in: {src: frame}, out: {dst: out}, params: {sigma: " +
         std::to_string(sigma) + ", radius: " + std::to_string(radius) + "}}\noutputs: [out]\n";
}

double max_error(const io::ImageF& got, const std::vector<double>& ref, bool half, double* worst_ulps = nullptr) {
  double worst = 0, ulps = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    const double e = std::fabs(double(got.data[i]) - ref[i]);
    worst = std::max(worst, e);
    if (half) ulps = std::max(ulps, e / test::half_ulp(ref[i]));
  }
  if (worst_ulps) *worst_ulps = ulps;
  return worst;
}

}  // namespace

TEST_CASE("gaussian matches the double-precision reference in rgba32f") {
  struct Case {
    uint32_t w, h;
    double sigma;
    int radius;
  };
  // Sizes not a multiple of the block; the blocked path (radius <= 32) and the per-pixel path (radius > 32);
  // a radius larger than the image.
  for (const Case c : {Case{37, 23, 1.0, 3}, Case{40, 33, 3.0, 8}, Case{19, 64, 6.0, 32}, Case{24, 20, 12.0, 40},
                       Case{9, 7, 20.0, 60}, Case{13, 11, 5.0, 31}}) {
    INFO("size " << c.w << "x" << c.h << " sigma " << c.sigma << " radius " << c.radius);
    const io::ImageF in = test::random_image(c.w, c.h, 4, 7);
    const auto out = test::run_graph(blur_graph("rgba32f", c.sigma, c.radius), {{"frame", in}});
    const double err = max_error(out.at("out"), test::reference_gaussian(in, c.sigma, c.radius), false);
    CHECK(err < 2e-6);
  }
}

TEST_CASE("gaussian in rgba16f is within half-float rounding of the reference") {
  for (const auto& [sigma, radius] : {std::pair{3.0, 8}, std::pair{1.5, 5}, std::pair{8.0, 40}}) {
    const io::ImageF in = test::random_image(48, 30, 4, 11);
    const auto out = test::run_graph(blur_graph("rgba16f", sigma, radius), {{"frame", in}});
    double ulps = 0;
    max_error(out.at("out"), test::reference_gaussian(in, sigma, radius), true, &ulps);
    INFO("sigma " << sigma << " radius " << radius << ": max error " << ulps << " half ulp");
    CHECK(ulps <= 1.0);
  }
}

TEST_CASE("gaussian of radius 0 or sigma 0 is the identity bit for bit") {
  const io::ImageF in = test::random_image(17, 9, 4, 3);
  for (const std::string& g : {blur_graph("rgba16f", 3.0, 0), blur_graph("rgba16f", 0.0, 6)}) {
    const auto out = test::run_graph(g, {{"frame", in}});
    CHECK(out.at("out").data == in.data);
  }
}

TEST_CASE("gaussian keeps a constant image constant single channel too") {
  for (const std::string fmt : {"rgba16f", "r32f"}) {
    const int channels = fmt == "r32f" ? 1 : 4;
    io::ImageF in = io::ImageF::filled(33, 21, channels, 0.7f);
    const auto out = test::run_graph(blur_graph(fmt, 4.0, 12), {{"frame", in}});
    double worst = 0;
    for (float v : out.at("out").data) worst = std::max(worst, std::fabs(double(v) - double(float(in.data[0]))));
    INFO(fmt << ": max deviation " << worst);
    CHECK(worst <= (channels == 1 ? 1e-6 : test::half_ulp(0.7)));
  }
}

TEST_CASE("gaussian repeated over frames gives the same image (steady-state barriers)") {
  const io::ImageF in = test::random_image(20, 20, 4, 5);
  const auto one = test::run_graph(blur_graph("rgba32f", 2.0, 6), {{"frame", in}}, 1);
  const auto three = test::run_graph(blur_graph("rgba32f", 2.0, 6), {{"frame", in}}, 3);
  CHECK(one.at("out").data == three.at("out").data);
}
