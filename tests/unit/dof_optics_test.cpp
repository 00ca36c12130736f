// Depth-of-field optics against docs/dof.md, docs/depth.md and hand-computed values.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "optics/depth.hpp"
#include "optics/dof.hpp"

using namespace vrg::optics;

TEST_CASE("the circle of confusion follows c = A|z - d_f|/z on both sides of the focus") {
  // A = 4 mm focused at 600 mm (EE267: the viewer focused on the screen).
  CHECK(coc_diameter_mm(4, 600, 600) == 0.0);
  CHECK(coc_diameter_mm(4, 600, 300) == Approx(4.0 * 300 / 300));  // |300 - 600|/300 = 1 -> 4 mm
  CHECK(coc_diameter_mm(4, 600, 1200) == Approx(4.0 * 600 / 1200));  // 2 mm behind
  CHECK(coc_diameter_mm(4, 600, 400) == Approx(4.0 * 200 / 400));    // 2 mm in front
  CHECK(coc_diameter_mm(4, 600, 1e12) == Approx(4.0).epsilon(1e-9));  // towards A at infinity
  CHECK(coc_diameter_mm(4, 600, std::numeric_limits<double>::infinity()) == 4.0);
  CHECK(coc_diameter_mm(4, 600, std::nan("")) == 4.0);  // NaN depth is far
  CHECK(coc_diameter_mm(0, 600, 123) == 0.0);            // pupil 0: no blur
  CHECK(std::isinf(coc_diameter_mm(4, std::numeric_limits<double>::infinity(), 500)));
}

TEST_CASE("the circle of confusion in pixels for two displays") {
  // A screen at the focal plane: radius = c/(2p). 24" 1080p at 600 mm: p = 531.4/1920 mm.
  const double p24 = 25.4 * 24 / std::sqrt(1 + 81.0 / 256) / 1920;
  CHECK(coc_radius_px(4, 600, 300, 600, p24) == Approx(4.0 / (2 * p24)));
  // Guenter's panel: 510 mm wide, 1920 px, at 590 mm; a point at 1180 mm: c = 4·590/1180 = 2 mm.
  const double pg = 510.0 / 1920;
  CHECK(coc_radius_px(4, 590, 1180, 590, pg) == Approx(2.0 / (2 * pg)));
  // Focus at infinity: the angular form, 0.5·A/z·D/p, finite.
  CHECK(coc_radius_px(4, std::numeric_limits<double>::infinity(), 1000, 590, pg) == Approx(0.5 * 4.0 / 1000 * 590 / pg));
  CHECK(coc_radius_px(0, 590, 100, 590, pg) == 0.0);
  CHECK(coc_radius_px(4, 590, std::nan(""), 590, pg) == Approx(0.5 * 4.0 / 590 * 590 / pg));
}

TEST_CASE("linear depth from each mapping at near 1 mm and far 1e9 mm matches the closed form") {
  const double n = 1, f = 1e9;
  for (double z : {1.0, 10.0, 1e3, 1e6, 1e9}) {
    // Double in, double out: the closed forms invert each other to rounding.
    CHECK(view_from_depth(depth_from_view(z, n, f, DepthMode::reversed), n, f, DepthMode::reversed) == Approx(z).epsilon(1e-12));
    CHECK(view_from_depth(depth_from_view(z, n, f, DepthMode::reversed_infinite), n, f, DepthMode::reversed_infinite) ==
          Approx(z).epsilon(1e-12));
    // Reversed-Z through float32 stays near 1e-7 relative (docs/depth.md).
    const float d = float(depth_from_view(z, n, f, DepthMode::reversed));
    CHECK(std::fabs(view_from_depth(d, n, f, DepthMode::reversed) - z) / z < 1e-6);
  }
  // Hand values: reversed d = n(f - z)/(z(f - n)); at z = 2n it is about 1/2. Infinite: d = n/z.
  CHECK(depth_from_view(2, n, f, DepthMode::reversed) == Approx(0.5).epsilon(1e-8));
  CHECK(depth_from_view(4, n, f, DepthMode::reversed_infinite) == 0.25);
  CHECK(view_from_depth(0.25, n, f, DepthMode::reversed_infinite) == 4.0);
}

TEST_CASE("inverse depth is one fma of the stored depth in every mapping, to float32 precision") {
  const double n = 1, f = 1e9;
  for (DepthMode mode : {DepthMode::standard, DepthMode::reversed, DepthMode::reversed_infinite}) {
    const InverseDepth inv = inverse_depth(n, f, mode);
    double worst = 0;
    for (int i = 0; i <= 400; ++i) {
      const double z = std::pow(10.0, 9.0 * i / 400);  // 1 mm .. 1e9 mm, log-spaced
      const double d = depth_from_view(z, n, f, mode);
      // Double: the identity itself, to rounding. Standard-Z cancels 1/n − d·(1/n − 1/f) in the far field, so its
      // bound grows as z/n times the double epsilon.
      const double tolerance = 1e-12 + (mode == DepthMode::standard ? 4e-16 * z / n : 0.0);
      CHECK(inv(d) == Approx(1.0 / z).epsilon(tolerance));
      if (mode == DepthMode::standard) continue;  // standard-Z stored as float32 loses the far field (optics.md)
      // As the shader evaluates it: float32 depth, float32 coefficients, one fma.
      const float got = std::fma(float(inv.scale), float(d), float(inv.offset));
      worst = std::max(worst, std::fabs(got * z - 1.0));
    }
    if (mode != DepthMode::standard) CHECK(worst < 4e-7);
  }
  CHECK(inverse_depth(n, f, DepthMode::reversed)(0.0) == Approx(1.0 / f));  // d = 0 is the far plane
  CHECK(inverse_depth(n, f, DepthMode::reversed_infinite)(0.0) == 0.0);     // and here infinity
}

TEST_CASE("euclidean distance grows with the pixel's angle off the axis") {
  const Frustum f{-100, 100, -50, 50, 100};  // 90 x 53 degrees
  CHECK(euclidean_distance_mm(500, f, 99.5, 49.5, 200, 100) == Approx(500.0));  // the centre pixel: on axis
  // The top-left pixel centre at (0.5, 0.5): x = -99.5, y = 49.5 on the near plane at 100 mm.
  CHECK(euclidean_distance_mm(500, f, 0, 0, 200, 100) == Approx(500 * std::sqrt(1 + 0.995 * 0.995 + 0.495 * 0.495)));
}
