// Small shared pieces: spelling hints, the Gaussian kernel, timing statistics.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/spelling.hpp"
#include "core/stats.hpp"
#include "optics/gaussian.hpp"

using namespace vrg;

TEST_CASE("edit distance counts insertions deletions substitutions and transpositions") {
  CHECK(edit_distance("gaussian", "gaussian") == 0);
  CHECK(edit_distance("gausian", "gaussian") == 1);
  CHECK(edit_distance("sigam", "sigma") == 1);
  CHECK(edit_distance("abc", "xyz") == 3);
  CHECK(edit_distance("", "abc") == 3);
}

TEST_CASE("did-you-mean suggests only plausible typos") {
  CHECK(did_you_mean("blured", {"blurred", "frame"}) == " (did you mean 'blurred'?)");
  CHECK(did_you_mean("zzzz", {"blurred", "frame"}).empty());
  CHECK(did_you_mean("Frame", {"frame"}) == " (did you mean 'frame'?)");
}

TEST_CASE("the Gaussian kernel is the normalised closed form") {
  const double sigma = 3.0;
  const auto w = optics::gaussian_half_kernel(sigma, 8);
  REQUIRE(w.size() == 9);
  double sum = w[0];
  for (size_t d = 1; d < w.size(); ++d) sum += 2 * w[d];
  CHECK(sum == Approx(1.0).epsilon(1e-15));
  // Ratios are exp(-d²/(2σ²)) whatever the normalisation.
  for (int d = 1; d <= 8; ++d) CHECK(w[size_t(d)] / w[0] == Approx(std::exp(-d * d / 18.0)).epsilon(1e-14));
  CHECK(optics::default_gaussian_radius(3.0) == 9);
  CHECK(optics::default_gaussian_radius(0.4) == 2);
  CHECK(optics::gaussian_half_kernel(0.0, 5) == std::vector<double>{1, 0, 0, 0, 0, 0});
  CHECK(optics::gaussian_half_kernel(2.0, 0) == std::vector<double>{1});
}

TEST_CASE("timing summaries: median nearest-rank p95 min and max") {
  const Summary s = summarize({5, 1, 3, 2, 4});
  CHECK(s.median == 3);
  CHECK(s.min == 1);
  CHECK(s.max == 5);
  CHECK(s.p95 == 5);
  CHECK(summarize({1, 2, 3, 4}).median == 2.5);
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(i);
  CHECK(summarize(hundred).p95 == 95);
  CHECK(summarize({}).count == 0);
}

TEST_CASE("the binomial kernels are EE267's and are normalised") {
  const auto w2 = optics::binomial_half_kernel(2);  // [1 4 6 4 1]/16
  CHECK(w2 == std::vector<double>{6.0 / 16, 4.0 / 16, 1.0 / 16});
  const auto w4 = optics::binomial_half_kernel(4);  // [1 8 28 56 70 56 28 8 1]/256
  CHECK(w4 == std::vector<double>{70.0 / 256, 56.0 / 256, 28.0 / 256, 8.0 / 256, 1.0 / 256});
  for (const auto& w : {w2, w4, optics::binomial_half_kernel(7)}) {
    double sum = w[0];
    for (size_t d = 1; d < w.size(); ++d) sum += 2 * w[d];
    CHECK(sum == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("the half-response sigma halves a sine at the cutoff frequency") {
  for (double f : {0.5, 0.25, 0.1}) {
    const double sigma = optics::gaussian_sigma_for_half_response(f);
    CHECK(std::exp(-2 * M_PI * M_PI * sigma * sigma * f * f) == Approx(0.5).epsilon(1e-12));
  }
  CHECK(optics::gaussian_sigma_for_half_response(0.5) == Approx(0.37478).epsilon(1e-4));
}
