// Lens distortion (docs/distortion.md): the warp, its slope, inverse, fold check and fitted inverse against
// hand-computed values of the published Cardboard v1 and Rift DK1 coefficients and the shipped headset profiles.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"

using namespace vrg;
using namespace vrg::optics;

namespace {

const std::vector<std::string> kDirs{std::string(VRGRAPH_SOURCE_DIR) + "/configs"};
const std::vector<std::string> kHeadsets{"cardboard_v1", "rift_cv1", "rift_dk1", "rift_dk2", "viewmaster_ee267"};

DisplayProfile profile(const std::string& name) {
  Diagnostics d;
  auto p = load_profile(name, kDirs, d);
  INFO(d.format());
  REQUIRE(p);
  return *p;
}

LensWarp polynomial(std::vector<double> k) { return {DistortionModel::polynomial, std::move(k), 1, {1, 1, 1}}; }
LensWarp panotools(std::vector<double> abcd) { return {DistortionModel::panotools, std::move(abcd), 1, {1, 1, 1}}; }

const LensWarp kCardboard = polynomial({0.441, 0.156});
const LensWarp kDk1 = panotools({1.003, -1.005, 0.403, 0.599});

}  // namespace

TEST_CASE("Cardboard v1 polynomial g(r) matches hand values") {
  CHECK(warp_factor(kCardboard, 0) == 1.0);
  CHECK(warp_factor(kCardboard, 0.5) == Approx(1 + 0.441 * 0.25 + 0.156 * 0.0625).epsilon(1e-15));  // 1.12
  CHECK(warp_factor(kCardboard, 1) == Approx(1.597).epsilon(1e-15));
  // r_s = r·g(r): 0.5 · 1.12 = 0.56.
  CHECK(warped_radius(kCardboard, 0.5, 1) == Approx(0.56).epsilon(1e-15));
}

TEST_CASE("Rift DK1 panotools g(r) matches hand values") {
  CHECK(warp_factor(kDk1, 0) == Approx(0.599).epsilon(1e-15));  // d
  // a/8 + b/4 + c/2 + d = 0.125375 - 0.25125 + 0.2015 + 0.599
  CHECK(warp_factor(kDk1, 0.5) == Approx(0.674625).epsilon(1e-14));
  CHECK(warp_factor(kDk1, 1) == Approx(1.0).epsilon(1e-14));  // a + b + c + d = 1 (docs/distortion.md)
}

TEST_CASE("chromatic aberration scales each channel's radius") {
  const LensWarp dk1 = lens_warp(profile("rift_dk1"));
  // docs/distortion.md: DK1 (s_R, s_G, s_B) = (0.985, 1.0, 1.015); at r = 1, r·g(r) = 1.
  CHECK(warped_radius(dk1, 1, 0) == Approx(0.985).epsilon(1e-14));
  CHECK(warped_radius(dk1, 1, 1) == Approx(1.0).epsilon(1e-14));
  CHECK(warped_radius(dk1, 1, 2) == Approx(1.015).epsilon(1e-14));
  // At r = 0.5: s_B · 0.5 · 0.674625.
  CHECK(warped_radius(dk1, 0.5, 2) == Approx(1.015 * 0.5 * 0.674625).epsilon(1e-14));
  const LensWarp cv1 = lens_warp(profile("rift_cv1"));
  CHECK(cv1.channel_scale[0] == 0.9952420);
  CHECK(cv1.channel_scale[2] == 1.0008074);
  CHECK_THROWS_AS(warped_radius(dk1, 1, 3), InputError);
}

TEST_CASE("lens_warp derives the radius scale per model") {
  const LensWarp cardboard = lens_warp(profile("cardboard_v1"));
  CHECK(cardboard.model == DistortionModel::polynomial);
  CHECK(cardboard.radius_scale_mm == 42.0);  // lens-to-panel
  CHECK(cardboard.k == std::vector<double>{0.441, 0.156});
  const LensWarp dk1 = lens_warp(profile("rift_dk1"));
  CHECK(dk1.model == DistortionModel::panotools);
  // OpenHMD's warp scale: max(s/2, (w' - s)/2) = max(31.75, (149.76 - 63.5)/2 = 43.13).
  CHECK(dk1.radius_scale_mm == Approx(43.13).epsilon(1e-14));
  // CV1: lenses IPD = 64 mm apart on a 122.8 mm panel: max(32, 29.4) = 32, the inner edge.
  CHECK(lens_warp(profile("rift_cv1")).radius_scale_mm == Approx(32.0).epsilon(1e-14));
}

TEST_CASE("max_eye_radius reaches the farthest corner of the half panel") {
  const DisplayProfile dk1p = profile("rift_dk1");
  // Corner (43.13, 46.8) mm from the lens centre, over the 43.13 mm warp scale.
  CHECK(max_eye_radius(dk1p, lens_warp(dk1p)) == Approx(std::hypot(43.13, 46.8) / 43.13).epsilon(1e-14));
  const DisplayProfile cb = profile("cardboard_v1");
  // Half panel 60.5 mm, lens centre 30 mm from the inner edge: corner (30.5, 34) mm, over 42 mm.
  CHECK(max_eye_radius(cb, lens_warp(cb)) == Approx(std::hypot(30.5, 34.0) / 42.0).epsilon(1e-14));
}

TEST_CASE("warp_slope matches hand values and a central finite difference") {
  CHECK(warp_slope(kCardboard, 1) == Approx(1 + 3 * 0.441 + 5 * 0.156).epsilon(1e-15));  // 3.103
  CHECK(warp_slope(kDk1, 1) == Approx(4 * 1.003 - 3 * 1.005 + 2 * 0.403 + 0.599).epsilon(1e-14));  // 2.402
  CHECK(warp_slope(kDk1, 0) == Approx(0.599).epsilon(1e-15));
  // Central difference error ~ h²/6 · |f'''| with h = 1e-5 and f''' below 100 here: < 1e-8.
  const double h = 1e-5;
  for (const LensWarp& w : {kCardboard, kDk1, polynomial({-0.3, 0.02, 0.001})}) {
    for (double r = 0.05; r <= 1.5; r += 0.05) {
      const double fd = (r + h) * warp_factor(w, r + h) - (r - h) * warp_factor(w, r - h);
      CHECK(warp_slope(w, r) == Approx(fd / (2 * h)).margin(1e-8));
    }
  }
}

TEST_CASE("unwarp round trips over the whole field of every shipped headset") {
  for (const std::string& name : kHeadsets) {
    const DisplayProfile p = profile(name);
    const LensWarp w = lens_warp(p);
    const double r_max = max_eye_radius(p, w);
    INFO(name << " r_max " << r_max);
    int bad = 0;
    for (int i = 0; i <= 2000; ++i) {
      const double r = r_max * i / 2000;
      const double r_s = r * warp_factor(w, r);
      const double back = unwarp_radius(w, r_s);
      if (std::abs(back * warp_factor(w, back) - r_s) > 1e-12) ++bad;
      // A monotonic warp has one root, so the radius itself comes back (slope >= 0.5 here: error <= 2e-12).
      if (std::abs(back - r) > 1e-11) ++bad;
    }
    CHECK(bad == 0);
  }
  CHECK(unwarp_radius(kDk1, 1.0) == Approx(1.0).margin(1e-12));  // r·g(r) = 1 at r = 1
  CHECK(unwarp_radius(kCardboard, 0.56) == Approx(0.5).margin(1e-12));
  CHECK(unwarp_radius(kCardboard, 0) == 0.0);
  CHECK_THROWS_AS(unwarp_radius(kCardboard, -1), InputError);
}

TEST_CASE("fold check finds the radius where the slope vanishes") {
  // k1 = -0.5: d(r - 0.5 r³)/dr = 1 - 1.5 r² = 0 at r = sqrt(2/3).
  const auto r = fold_radius(polynomial({-0.5}), 1.0);
  REQUIRE(r);
  CHECK(*r == Approx(std::sqrt(2.0 / 3.0)).margin(1e-9));
  CHECK_FALSE(fold_radius(polynomial({-0.5}), 0.8));  // 0.8 < 0.8165: still monotonic
  // Panotools (0, 0, -1, 1): r·g = r - r², slope 1 - 2r = 0 at r = 0.5.
  const auto p = fold_radius(panotools({0, 0, -1, 1}), 2.0);
  REQUIRE(p);
  CHECK(*p == Approx(0.5).margin(1e-9));
  // d = 0: the slope is 0 at the centre itself.
  CHECK(fold_radius(panotools({0.1, 0, 0, 0}), 1.0) == 0.0);
}

TEST_CASE("fold check passes every shipped headset over its eye radius") {
  for (const std::string& name : kHeadsets) {
    const DisplayProfile p = profile(name);
    const LensWarp w = lens_warp(p);
    INFO(name);
    CHECK_FALSE(fold_radius(w, max_eye_radius(p, w)));
  }
}

TEST_CASE("zero coefficients give the identity warp") {
  for (const LensWarp& w : {polynomial({}), panotools({0, 0, 0, 1}), LensWarp{}}) {
    for (double r : {0.0, 0.3, 1.0, 2.5}) {
      CHECK(warp_factor(w, r) == 1.0);
      CHECK(warped_radius(w, r, 1) == r);
      CHECK(warp_slope(w, r) == 1.0);
      CHECK(unwarp_radius(w, r) == Approx(r).margin(1e-12));
    }
    CHECK_FALSE(fold_radius(w, 10.0));
  }
  const LensWarp none = lens_warp(profile("desktop_1080p_600mm"));
  CHECK(none.model == DistortionModel::none);
  CHECK(fit_inverse(none, 1.0).max_error == 0.0);
}

TEST_CASE("fitted inverse polynomial approximates the exact inverse") {
  struct Case {
    const char* name;
    int terms;
    bool to_corner;  // r_s range: to the eye's farthest corner, or to r = 1 (the warp scale's edge)
    double bound;    // about 1.25x the max error measured when this test was written (WARNed below)
  };
  // Why these bounds: Cardboard (42 mm radius unit, 0.063 mm pixels): 4 terms err 0.006 = 0.25 mm, about 4 px;
  // 6 terms 0.0009 = 0.04 mm, under a pixel and under 1e-3 of the range. The DK1 inverse has a branch point where
  // d(r g)/dr = 0 at r = -0.29, i.e. r_s = -0.11, just outside [0, r_s_max], so polynomials converge slowly: over
  // the corner range 4 terms leave 0.033 (1.4 mm, 12 px) and 8 terms still 0.011; to r = 1, 6 terms leave 4.5e-4.
  // A pixel-exact inverse takes unwarp_radius or a mesh (docs/distortion.md), not this fit.
  const std::vector<Case> cases{{"cardboard_v1", 4, true, 0.0075},
                                {"cardboard_v1", 6, true, 1.0e-3},
                                {"rift_dk1", 4, true, 0.04},
                                {"rift_dk1", 6, false, 6.0e-4}};
  for (const Case& c : cases) {
    const DisplayProfile p = profile(c.name);
    const LensWarp w = lens_warp(p);
    const double r_max = c.to_corner ? max_eye_radius(p, w) : 1.0;
    const double r_s_max = r_max * warp_factor(w, r_max);
    const InverseFit fit = fit_inverse(w, r_s_max, c.terms);
    WARN(c.name << ": r_s in [0, " << r_s_max << "], " << c.terms << "-term inverse fit max error " << fit.max_error
                << " (" << fit.max_error / r_s_max << " of the range)");
    CHECK(fit.q.size() == static_cast<size_t>(c.terms));
    CHECK(fit.max_error < c.bound);
    // The error measured here, forward from r (no inverse needed), never exceeds the fit's own claim by much.
    double err = 0;
    for (int i = 0; i <= 3001; ++i) {
      const double r = r_max * i / 3001;
      err = std::max(err, std::abs(fitted_inverse_radius(fit, r * warp_factor(w, r)) - r));
    }
    CHECK(err < c.bound);
    CHECK(err <= fit.max_error * 1.01);
  }
  // Panotools' fit starts at the exact central slope 1/d; Cardboard's at 1.
  CHECK(fit_inverse(kDk1, 1.0).q0 == Approx(1 / 0.599).epsilon(1e-15));
  CHECK(fit_inverse(kCardboard, 1.0).q0 == 1.0);
}

TEST_CASE("the render target for distortion is the panel half without a warp and larger with a barrel warp") {
  Diagnostics d;
  const std::vector<std::string> dirs{std::string(VRGRAPH_SOURCE_DIR) + "/configs"};
  auto cardboard = load_profile("cardboard_v1", dirs, d);
  REQUIRE(cardboard);
  const Extent half = eye_resolution(*cardboard);
  LensWarp identity = lens_warp(*cardboard);
  identity.k = {0, 0};
  CHECK(render_size_for_distortion(*cardboard, identity, Eye::left) == half);  // g = 1: one pixel per pixel
  const LensWarp w = lens_warp(*cardboard);
  const Extent e = render_size_for_distortion(*cardboard, w, Eye::left);
  // Along the row through the lens centre the sampled extent is at least L·g(L·δ) + R·g(R·δ) pixels (g(0) = 1),
  // with L, R the distances to the viewport's left and right edges: a lower bound computed by hand from g.
  const double cx = lens_center_uv(*cardboard, Eye::left).x * half.width, delta = cardboard->width_mm / cardboard->width_px / w.radius_scale_mm;
  const double row = cx * warp_factor(w, cx * delta) + (half.width - cx) * warp_factor(w, (half.width - cx) * delta);
  CHECK(double(e.width) >= std::floor(row));
  CHECK(e.width > half.width);
  CHECK(e.height > half.height);
}

TEST_CASE("lens warps the profile cannot make and inverses the warp cannot give are errors") {
  // A profile built by hand, past the loader's checks: lens_warp still refuses what it cannot evaluate.
  DisplayProfile p = profile("rift_dk1");
  p.distortion.coefficients = {1, 2};
  CHECK_THROWS_WITH(lens_warp(p), Catch::Contains("panotools distortion takes 4 coefficients [a, b, c, d], got 2"));
  p = profile("cardboard_v1");
  p.lens_to_panel_mm = 0;  // polynomial radius unit: the lens-to-panel distance
  CHECK_THROWS_WITH(lens_warp(p), Catch::Contains("the distortion's radius scale is"));
  // k1 = -0.5: r·g(r) = r − r³/2 peaks at r = sqrt(2/3) with sqrt(2/3)·(2/3) = 0.5443; nothing maps to 0.6.
  CHECK_THROWS_WITH(unwarp_radius(polynomial({-0.5}), 0.6), Catch::Contains("never reaches"));
  CHECK_NOTHROW(unwarp_radius(polynomial({-0.5}), 0.5));
  CHECK_THROWS_WITH(fit_inverse(kCardboard, 0), Catch::Contains("needs r_s_max > 0"));
  CHECK_THROWS_WITH(fit_inverse(kCardboard, 1, 0), Catch::Contains("at least one term"));
}
