// Foveation plans (docs/foveation.md): acuity model, layer bounds, squares and render sizes against closed
// forms and numbers computed by hand (square edges were checked to lie far from pixel boundaries).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/diagnostics.hpp"
#include "optics/foveation.hpp"

using namespace vrg;
using namespace vrg::optics;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double guenter_pitch = 510.0 / 1920.0;  // docs/foveation.md: 1920x1080 panel 51 cm wide, seen from 59 cm
constexpr double guenter_distance = 590.0;

FoveationGeometry guenter_desktop(double gx = 960, double gy = 540) {
  FoveationGeometry g;
  g.display_px = {1920, 1080};
  g.pixel_pitch_mm = guenter_pitch;
  g.viewer_distance_mm = guenter_distance;
  g.gaze_x_px = gx;
  g.gaze_y_px = gy;
  return g;
}

double guenter_va_deg() { return 2.0 * std::atan(guenter_pitch / (2.0 * guenter_distance)) * 180.0 / std::numbers::pi; }

PlanOptions factors(std::vector<double> s) {
  PlanOptions o;
  o.layers = int(s.size());
  o.sampling_factors = std::move(s);
  return o;
}

PlanOptions optimised(int layers) {
  PlanOptions o;
  o.layers = layers;
  o.optimize = true;
  return o;
}

void check_square(const LayerPlan& l, int x0, int y0, int x1, int y1) {
  CHECK(std::vector<int>{l.x0, l.y0, l.x1, l.y1} == std::vector<int>{x0, y0, x1, y1});
}

// What every plan must satisfy whatever the gaze: squares inside the display, sane sizes, outermost covers all.
void check_valid(const FoveationPlan& p, Extent d) {
  REQUIRE_FALSE(p.layers.empty());
  uint64_t sum = 0;
  for (const LayerPlan& l : p.layers) {
    CHECK_FALSE(l.empty());
    CHECK((l.x0 >= 0 && l.y0 >= 0 && l.x1 <= int(d.width) && l.y1 <= int(d.height)));
    CHECK((l.render_px.width >= 1 && l.render_px.height >= 1 && std::isfinite(l.sampling_factor)));
    sum += l.render_px.pixels();
  }
  check_square(p.layers.back(), 0, 0, int(d.width), int(d.height));
  CHECK(p.layers.back().eccentricity_deg == inf);
  CHECK(p.rendered_pixels == sum);
  CHECK(p.display_pixels == d.pixels());
  CHECK(std::isfinite(p.savings));
  CHECK(p.savings > 0);
}

}  // namespace

TEST_CASE("MAR grows linearly with eccentricity from one 48th of a degree") {
  const AcuityModel a;
  CHECK(mar_deg(a, 0) == Approx(1.0 / 48).epsilon(1e-15));
  CHECK(mar_deg(a, 10) == Approx(0.275 + 1.0 / 48).epsilon(1e-15));  // 0.0275·10 + 1/48
  CHECK(mar_deg({0.022, 0.02}, 30) == Approx(0.68).epsilon(1e-15));
}

TEST_CASE("layer eccentricity inverts the MAR line and clamps at zero") {
  const AcuityModel a;
  // ω* = 0.05: e(4) = (0.2 − 1/48)/0.0275 = 8.6/1.32, e(8) = (0.4 − 1/48)/0.0275 = 18.2/1.32.
  CHECK(layer_eccentricity_deg(a, 0.05, 4) == Approx(8.6 / 1.32).epsilon(1e-13));
  CHECK(layer_eccentricity_deg(a, 0.05, 8) == Approx(18.2 / 1.32).epsilon(1e-13));
  CHECK(layer_eccentricity_deg(a, 0.01, 2) == 0.0);  // 0.02 < 1/48: invisible everywhere
  CHECK(layer_eccentricity_deg({0.0, 1.0 / 48}, 0.05, 2) == inf);
  CHECK(layer_eccentricity_deg({1e-12, 1.0 / 48}, 0.05, 2) == Approx((0.1 - 1.0 / 48) / 1e-12).epsilon(1e-12));
}

TEST_CASE("EE267 layer bounds sit where the MAR reaches 8 and 16 pixel angles") {
  // VA = 0.025° exactly: d = 1000 mm, p = 2d·tan(VA/2). s = 4 and 8 give MAR 8·VA and 16·VA with ω* = 2·VA.
  FoveationGeometry g = guenter_desktop();
  g.viewer_distance_mm = 1000;
  g.pixel_pitch_mm = 2000 * std::tan(0.0125 * std::numbers::pi / 180);
  const FoveationPlan p = plan_foveation(g, AcuityModel{}, factors({1, 4, 8}));
  REQUIRE(p.layers.size() == 3);
  CHECK(p.display_mar_deg == Approx(0.05).epsilon(1e-12));
  CHECK(p.layers[0].eccentricity_deg == Approx(8.6 / 1.32).epsilon(1e-10));   // 6.515°
  CHECK(p.layers[1].eccentricity_deg == Approx(18.2 / 1.32).epsilon(1e-10));  // 13.788°
  CHECK(p.layers[0].mar_deg == Approx(0.05).epsilon(1e-12));
  CHECK(p.layers[1].mar_deg == Approx(0.2).epsilon(1e-12));
  CHECK(p.layers[2].mar_deg == Approx(0.4).epsilon(1e-12));
  for (const LayerPlan& l : p.layers) CHECK(l.blur_radius_px == 0.0);
}

TEST_CASE("exact and small-angle squares differ at 10 degrees from the gaze") {
  FoveationGeometry g = guenter_desktop();
  // exact 590·tan(10°)/(510/1920) = 391.6533 px; small angle 10°/VA = 10/0.0257952 = 387.6684 px.
  CHECK(square_half_size_px(g, 10) == Approx(391.65334068).epsilon(1e-9));
  CHECK(square_half_size_px(g, 90) == inf);
  g.exact_eccentricity = false;
  CHECK(square_half_size_px(g, 10) == Approx(387.66843334).epsilon(1e-9));

  // A slope that puts e(2) at 10°: the fovea square is [960 ± r] x [540 ± r], rounded outward.
  const double w_star = 2 * guenter_va_deg();
  const AcuityModel a{(2 * w_star - 1.0 / 48) / 10, 1.0 / 48};
  g.exact_eccentricity = true;
  const FoveationPlan exact = plan_foveation(g, a, factors({1, 2}));
  REQUIRE(exact.layers.size() == 2);
  check_square(exact.layers[0], 568, 148, 1352, 932);
  g.exact_eccentricity = false;
  const FoveationPlan small = plan_foveation(g, a, factors({1, 2}));
  REQUIRE(small.layers.size() == 2);
  check_square(small.layers[0], 572, 152, 1348, 928);
}

TEST_CASE("render resolution is the square size over the factor rounded up") {
  // m = 0.0275, ω* = 2·0.0257952°: e(2) = 2.9945° (r = 116.19 px), e(7) = 12.3745° (r = 487.32 px).
  const FoveationPlan p = plan_foveation(guenter_desktop(), AcuityModel{}, factors({1, 2, 7}));
  REQUIRE(p.layers.size() == 3);
  check_square(p.layers[0], 843, 423, 1077, 657);
  CHECK(p.layers[0].render_px == Extent{234, 234});
  check_square(p.layers[1], 472, 52, 1448, 1028);
  CHECK(p.layers[1].render_px == Extent{488, 488});  // 976/2
  CHECK(p.layers[2].render_px == Extent{275, 155});  // ceil(1920/7 = 274.3), ceil(1080/7 = 154.3)
  CHECK(p.rendered_pixels == 234u * 234 + 488u * 488 + 275u * 155);  // 335525
  CHECK(p.savings == Approx(2073600.0 / 335525).epsilon(1e-12));
  CHECK(p.layers[0].eccentricity_deg == Approx((2 * 2 * guenter_va_deg() - 1.0 / 48) / 0.0275).epsilon(1e-12));
}

TEST_CASE("savings never fall as the acuity slope grows") {
  const std::vector<double> slopes{0.002, 0.005, 0.01, 0.022, 0.0275, 0.05, 0.1, 0.3, 1.0};
  for (const PlanOptions& o : {factors({1, 2, 4}), optimised(3), optimised(4)}) {
    std::vector<double> s;
    for (double m : slopes) s.push_back(plan_foveation(guenter_desktop(), {m, 1.0 / 48}, o).savings);
    for (size_t i = 1; i < s.size(); ++i) CHECK(s[i] >= s[i - 1]);
    CHECK(s.back() > s.front());
  }
}

TEST_CASE("a vanishing acuity slope leaves one full-density layer and savings of exactly 1") {
  for (double m : {1e-12, 0.0}) {
    for (bool exact : {true, false}) {
      FoveationGeometry g = guenter_desktop();
      g.exact_eccentricity = exact;
      for (const PlanOptions& o : {factors({1, 2, 4}), optimised(3), optimised(4)}) {
        const FoveationPlan p = plan_foveation(g, {m, 1.0 / 48}, o);
        REQUIRE(p.layers.size() == 1);
        CHECK(p.layers[0].sampling_factor == 1.0);
        CHECK(p.layers[0].render_px == Extent{1920, 1080});
        CHECK(p.savings == 1.0);
        check_valid(p, g.display_px);
      }
    }
  }
}

TEST_CASE("a huge acuity slope collapses the inner layers") {
  const AcuityModel a{1e6, 1.0 / 48};
  const FoveationPlan fixed = plan_foveation(guenter_desktop(), a, factors({1, 2, 4}));
  REQUIRE(fixed.layers.size() == 1);
  CHECK(fixed.layers[0].sampling_factor == 4.0);
  CHECK(fixed.layers[0].render_px == Extent{480, 270});
  CHECK(fixed.savings == 16.0);
  // The optimiser then takes the coarsest factor allowed: 16, ceil(1920/16) x ceil(1080/16) = 120 x 68.
  const FoveationPlan best = plan_foveation(guenter_desktop(), a, optimised(3));
  REQUIRE(best.layers.size() == 1);
  CHECK(best.layers[0].sampling_factor == 16.0);
  CHECK(best.layers[0].render_px == Extent{120, 68});
  CHECK(best.savings == Approx(2073600.0 / 8160).epsilon(1e-12));
}

TEST_CASE("a gaze at the top-left corner clips the squares to the display") {
  const FoveationPlan p = plan_foveation(guenter_desktop(0, 0), AcuityModel{}, factors({1, 2, 4}));
  REQUIRE(p.layers.size() == 3);
  check_square(p.layers[0], 0, 0, 117, 117);  // r = 116.19
  check_square(p.layers[1], 0, 0, 263, 263);  // r = 262.76
  CHECK(p.layers[1].render_px == Extent{132, 132});
  CHECK(p.layers[2].render_px == Extent{480, 270});
  check_valid(p, {1920, 1080});
}

TEST_CASE("a gaze off the display gives clipped valid layers") {
  for (auto [gx, gy] : {std::pair{-500.0, -500.0}, std::pair{5000.0, 540.0}}) {
    const FoveationGeometry g = guenter_desktop(gx, gy);
    // Both inner squares (r = 116 and 263 px) lie wholly off the display: only the outer layer is needed.
    const FoveationPlan fixed = plan_foveation(g, AcuityModel{}, factors({1, 2, 4}));
    REQUIRE(fixed.layers.size() == 1);
    CHECK(fixed.layers[0].render_px == Extent{480, 270});
    check_valid(fixed, g.display_px);
    check_valid(plan_foveation(g, AcuityModel{}, optimised(4)), g.display_px);
    PlanOptions split;
    split.scheme = LayerScheme::fixed_split;
    check_valid(plan_foveation(g, AcuityModel{}, split), g.display_px);
  }
}

TEST_CASE("plans with one to four layers end at e of the next factor") {
  const double w_star = 2 * guenter_va_deg();
  const std::vector<std::vector<double>> sets{{1}, {1, 2}, {1, 2, 4}, {1, 2, 4, 8}};
  for (const auto& s : sets) {
    const FoveationPlan p = plan_foveation(guenter_desktop(), AcuityModel{}, factors(s));
    REQUIRE(p.layers.size() == s.size());  // the s = 8 square (r = 564 px) still misses the display's sides
    for (size_t i = 0; i + 1 < s.size(); ++i)
      CHECK(p.layers[i].eccentricity_deg == Approx((s[i + 1] * w_star - 1.0 / 48) / 0.0275).epsilon(1e-12));
    for (size_t i = 0; i < s.size(); ++i) CHECK(p.layers[i].sampling_factor == s[i]);
    check_valid(p, {1920, 1080});
  }
  const FoveationPlan one = plan_foveation(guenter_desktop(), AcuityModel{}, factors({1}));
  CHECK(one.savings == 1.0);
  for (int n = 1; n <= 4; ++n) {
    const std::vector<double> f = optimal_sampling_factors(guenter_desktop(), AcuityModel{}, n);
    REQUIRE(f.size() == size_t(n));
    CHECK(f[0] == 1.0);
    for (size_t i = 1; i < f.size(); ++i) CHECK((f[i] > f[i - 1] && f[i] <= 16.0));
  }
}

TEST_CASE("fixed split puts boundaries at i over n of the farthest corner") {
  PlanOptions o;
  o.scheme = LayerScheme::fixed_split;
  const FoveationPlan p = plan_foveation(guenter_desktop(), AcuityModel{}, o);
  // E = atan(hypot(960, 540)·p/d) = 26.3762°; boundaries E/3 = 8.7921°, 2E/3 = 17.5842°.
  const double big_e = std::atan(std::hypot(960.0, 540.0) * guenter_pitch / guenter_distance) * 180 / std::numbers::pi;
  CHECK(big_e == Approx(26.37623686).epsilon(1e-9));
  REQUIRE(p.layers.size() == 3);
  CHECK(p.layers[0].eccentricity_deg == Approx(big_e / 3).epsilon(1e-12));
  CHECK(p.layers[1].eccentricity_deg == Approx(2 * big_e / 3).epsilon(1e-12));
  CHECK(p.layers[2].eccentricity_deg == inf);
  // ω at the inner edges: ω0, ω(E/3) = 0.262616°, ω(2E/3) = 0.504398°; s = ω/ω*, the fovea 1.
  CHECK(p.layers[0].mar_deg == Approx(1.0 / 48).epsilon(1e-12));
  CHECK(p.layers[1].mar_deg == Approx(0.0275 * big_e / 3 + 1.0 / 48).epsilon(1e-12));
  CHECK(p.layers[2].mar_deg == Approx(0.0275 * 2 * big_e / 3 + 1.0 / 48).epsilon(1e-12));
  CHECK(p.layers[0].sampling_factor == 1.0);
  CHECK(p.layers[1].sampling_factor == Approx(5.09038706).epsilon(1e-8));
  CHECK(p.layers[2].sampling_factor == Approx(9.77695284).epsilon(1e-8));
  // blur = d·tan(ω/2)/p, ω in radians: 0.40382, 5.09040, 9.77702 px.
  CHECK(p.layers[0].blur_radius_px == Approx(0.40382128).epsilon(1e-7));
  CHECK(p.layers[1].blur_radius_px == Approx(5.09039589).epsilon(1e-8));
  CHECK(p.layers[2].blur_radius_px == Approx(9.77701582).epsilon(1e-8));
  // Squares: r = 343.54 px and 703.92 px around (960, 540).
  check_square(p.layers[0], 616, 196, 1304, 884);
  check_square(p.layers[1], 256, 0, 1664, 1080);
  CHECK(p.layers[1].render_px == Extent{277, 213});  // ceil(1408/5.0904), ceil(1080/5.0904)
  CHECK(p.layers[2].render_px == Extent{197, 111});  // ceil(1920/9.777), ceil(1080/9.777)
}

TEST_CASE("optimised factors never render more than hand-picked ones") {
  const FoveationGeometry g = guenter_desktop();
  for (double m : {0.022, 0.0275}) {
    const AcuityModel a{m, 1.0 / 48};
    const std::vector<std::vector<double>> sets{{1, 2},       {1, 4},          {1, 1.5, 3},   {1, 2, 4},
                                                {1, 3, 6},    {1, 4, 8},       {1, 2.5, 6.3}, {1, 2, 4, 8},
                                                {1, 1.5, 3, 6}, {1, 3, 6, 12}, {1, 2, 5, 16}};
    for (const auto& s : sets) {
      const FoveationPlan best = plan_foveation(g, a, optimised(int(s.size())));
      CHECK(best.rendered_pixels <= plan_foveation(g, a, factors(s)).rendered_pixels);
      for (size_t i = 1; i < best.layers.size(); ++i)
        CHECK(best.layers[i].sampling_factor > best.layers[i - 1].sampling_factor);
    }
  }
}

TEST_CASE("Guenter desktop setup with three optimised layers") {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> f4 = optimal_sampling_factors(guenter_desktop(), AcuityModel{}, 4);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const FoveationPlan p = plan_foveation(guenter_desktop(), AcuityModel{}, PlanOptions{});  // defaults: optimise 3
  REQUIRE(p.layers.size() == 3);
  WARN("Guenter desktop 1920x1080, 510 mm at 590 mm, m = 0.0275: factors 1, " << p.layers[1].sampling_factor << ", "
       << p.layers[2].sampling_factor << "; rendered " << p.rendered_pixels << " px; savings " << p.savings
       << "x (4-layer optimisation took " << ms << " ms, factors up to " << f4.back() << ")");
  CHECK(p.savings > 1.0);
  CHECK(p.savings < 1920.0 * 1080.0);
  check_valid(p, {1920, 1080});
}

TEST_CASE("foveation geometry uses the seen pixel of a desktop or a headset eye") {
  DisplayProfile d;
  d.width_px = 1920;
  d.height_px = 1080;
  d.width_mm = 510;
  d.height_mm = 286.875;
  d.viewer_distance_mm = 590;
  const FoveationGeometry g = foveation_geometry(d, 100, 200);
  CHECK(g.display_px == Extent{1920, 1080});
  CHECK(g.pixel_pitch_mm == Approx(510.0 / 1920).epsilon(1e-15));
  CHECK(g.viewer_distance_mm == 590.0);
  CHECK((g.gaze_x_px == 100.0 && g.gaze_y_px == 200.0 && g.exact_eccentricity));
  // View-Master (docs/stereo.md): M = 40/(40 − 39) = 40, image 40·39/1 = 1560 mm + 18 mm eye relief; 960 px per eye.
  DisplayProfile h = d;
  h.kind = DisplayKind::headset;
  h.width_mm = 132.5;
  h.height_mm = 74.5;
  h.focal_length_mm = 40;
  h.lens_to_panel_mm = 39;
  h.eye_relief_mm = 18;
  const FoveationGeometry e = foveation_geometry(h, 480, 540);
  CHECK(e.display_px == Extent{960, 1080});
  CHECK(e.pixel_pitch_mm == Approx(132.5 / 1920 * 40).epsilon(1e-12));
  CHECK(e.viewer_distance_mm == Approx(1578).epsilon(1e-12));
}

TEST_CASE("invalid foveation inputs throw InputError naming the problem") {
  const FoveationGeometry g = guenter_desktop();
  const AcuityModel a;
  PlanOptions o = factors({1, 2, 4});
  o.layers = 5;
  CHECK_THROWS_WITH(plan_foveation(g, a, o), Catch::Contains("layers must be 1 to 4, got 5"));
  o.layers = 0;
  CHECK_THROWS_AS(plan_foveation(g, a, o), InputError);
  CHECK_THROWS_AS(optimal_sampling_factors(g, a, 5), InputError);
  CHECK_THROWS_WITH(plan_foveation(g, a, factors({1, 4, 2})), Catch::Contains("must increase"));
  CHECK_THROWS_WITH(plan_foveation(g, a, factors({1, 2, 2})), Catch::Contains("must increase"));
  CHECK_THROWS_WITH(plan_foveation(g, a, factors({0.5, 2, 4})), Catch::Contains("below 1"));
  CHECK_THROWS_WITH(plan_foveation(g, a, factors({2, 3, 4})), Catch::Contains("must be 1"));
  PlanOptions wrong_count = factors({1, 2});
  wrong_count.layers = 3;
  CHECK_THROWS_WITH(plan_foveation(g, a, wrong_count), Catch::Contains("expected 3 sampling factors"));
  PlanOptions split = factors({1, 2, 4});
  split.scheme = LayerScheme::fixed_split;
  CHECK_THROWS_WITH(plan_foveation(g, a, split), Catch::Contains("guenter scheme only"));
  for (double bad : {0.0, -1.0}) {
    FoveationGeometry pitch = g, distance = g;
    pitch.pixel_pitch_mm = bad;
    distance.viewer_distance_mm = bad;
    CHECK_THROWS_WITH(plan_foveation(pitch, a, PlanOptions{}), Catch::Contains("pixel pitch must be positive"));
    CHECK_THROWS_WITH(plan_foveation(distance, a, PlanOptions{}), Catch::Contains("viewer distance must be positive"));
  }
  FoveationGeometry empty = g;
  empty.display_px = {0, 1080};
  CHECK_THROWS_WITH(plan_foveation(empty, a, PlanOptions{}), Catch::Contains("no pixels"));
}

TEST_CASE("layer schemes have stable names") {
  CHECK(layer_scheme_name(LayerScheme::guenter) == "guenter");
  CHECK(layer_scheme_name(LayerScheme::fixed_split) == "fixed_split");
}
