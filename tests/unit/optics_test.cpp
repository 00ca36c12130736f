// Display geometry, thin-lens HMD, stereo frusta and views, Vulkan projection and depth mappings, each against the
// closed forms and hand-computed numbers of docs/optics.md, docs/stereo.md and docs/depth.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/diagnostics.hpp"
#include "optics/depth.hpp"
#include "optics/display.hpp"
#include "optics/hmd.hpp"
#include "optics/projection.hpp"
#include "optics/stereo.hpp"

using namespace vrg;
using namespace vrg::optics;

namespace {

// 600 x 340 mm screen, 2000 px wide, viewed from 600 mm, IPD 64 mm.
DisplayProfile hand_desktop() {
  DisplayProfile p;
  p.kind = DisplayKind::desktop;
  p.width_px = 2000;
  p.height_px = 1133;
  p.width_mm = 600;
  p.height_mm = 340;
  p.viewer_distance_mm = 600;
  p.ipd_mm = 64;
  return p;
}

// EE267's View-Master (docs/stereo.md): f 40, d' 39, e_r 18, panel 132.5 x 74.5 mm, IPD 64, lenses IPD apart.
DisplayProfile viewmaster() {
  DisplayProfile p;
  p.kind = DisplayKind::headset;
  p.width_px = 1920;
  p.height_px = 1080;
  p.width_mm = 132.5;
  p.height_mm = 74.5;
  p.focal_length_mm = 40;
  p.lens_to_panel_mm = 39;
  p.eye_relief_mm = 18;
  p.ipd_mm = 64;
  p.lens_separation_mm = 64;
  return p;
}

void check_frustum(const Frustum& f, double l, double r, double b, double t) {
  CHECK(f.left == Approx(l).epsilon(1e-12));
  CHECK(f.right == Approx(r).epsilon(1e-12));
  CHECK(f.bottom == Approx(b).epsilon(1e-12));
  CHECK(f.top == Approx(t).epsilon(1e-12));
}

glm::dvec3 ndc(const glm::dmat4& m, const glm::dvec3& p) {
  const glm::dvec4 c = m * glm::dvec4(p, 1.0);
  return glm::dvec3(c) / c.w;
}

}  // namespace

TEST_CASE("pixel pitch and visual angle of a 0.3 mm pixel at 600 mm") {
  const DisplayProfile p = hand_desktop();
  CHECK(pixel_pitch_mm(p) == Approx(0.3).epsilon(1e-15));
  // 2·atan(0.15/600) = 0.5 mrad less 1e-11: 0.0286478892 deg.
  CHECK(pixel_visual_angle_deg(0.3, 600) == Approx(0.0286478892).epsilon(1e-8));
  CHECK(display_mar_deg(0.3, 600) == Approx(0.0572957783).epsilon(1e-8));
  CHECK(eccentricity_deg(300, 400, 500) == Approx(45.0).epsilon(1e-14));  // a 3-4-5 triangle
  CHECK(eye_resolution(p) == Extent{2000, 1133});
}

TEST_CASE("a 27 inch 16:9 diagonal gives a 597.7 mm wide screen") {
  const ScreenSize s = screen_size_from_diagonal(27, 1920, 1080);
  CHECK(s.width_mm == Approx(597.7265034).epsilon(1e-9));
  CHECK(s.height_mm == Approx(336.2211581).epsilon(1e-9));
  CHECK(screen_height_from_width(510, 1920, 1080) == Approx(286.875).epsilon(1e-15));
}

TEST_CASE("desktop off-axis frusta of both eyes match their closed form") {
  const DisplayProfile p = hand_desktop();
  // n = 100: l = -100(600 - 64)/1200, r = 100(600 + 64)/1200, t = 100·340/1200.
  check_frustum(eye_frustum(p, Eye::left, 100), -44.666666666666667, 55.333333333333333, -28.333333333333333,
                28.333333333333333);
  check_frustum(eye_frustum(p, Eye::right, 100), -55.333333333333333, 44.666666666666667, -28.333333333333333,
                28.333333333333333);
  check_frustum(eye_frustum(p, Eye::mono, 100), -50, 50, -28.333333333333333, 28.333333333333333);
  const FieldOfView fov = field_of_view(eye_frustum(p, Eye::left, 100));
  CHECK(fov.left_deg == Approx(24.0687233).epsilon(1e-8));  // atan(67/150)
  CHECK(fov.top_deg == Approx(std::atan(340.0 / 1200) * 180 / std::numbers::pi).epsilon(1e-14));
  const glm::dvec2 c = lens_center_uv(p, Eye::left);
  CHECK(c.x == Approx(0.5 - 32.0 / 600).epsilon(1e-14));
  CHECK(c.y == 0.5);
}

TEST_CASE("headset frusta of both eyes match the thin-lens closed form for the View-Master") {
  const DisplayProfile p = viewmaster();
  // d = 40·39/1 = 1560, M = 40, D = 1578; n = 100: t = 100·40·37.25/1578, r = 100·40·32/1578,
  // l = -100·40·34.25/1578.
  check_frustum(eye_frustum(p, Eye::left, 100), -86.81875792141952, 81.11533586818759, -94.4233206590621,
                94.4233206590621);
  check_frustum(eye_frustum(p, Eye::right, 100), -81.11533586818759, 86.81875792141952, -94.4233206590621,
                94.4233206590621);
  CHECK(lens_center_uv(p, Eye::left).x == Approx(0.5169811320754717).epsilon(1e-14));  // 1 - 64/132.5
  CHECK(lens_center_uv(p, Eye::right).x == Approx(0.4830188679245283).epsilon(1e-14));
  CHECK(lens_center_uv(p, Eye::right).y == 0.5);
  CHECK(eye_resolution(p) == Extent{960, 1080});
}

TEST_CASE("an eye 2 mm outside its lens axis shifts the headset frustum by the eye offset") {
  DisplayProfile p = viewmaster();
  p.lens_separation_mm = 60;  // lenses at -30 and +30, eyes at -32 and +32
  // Left half-panel relative to the lens: [(60 - 132.5)/2, 30] = [-36.25, 30], magnified 40x, then seen from an
  // eye 2 mm to the left: [-1450 + 2, 1200 + 2] mm at D = 1578, scaled to n = 100.
  check_frustum(eye_frustum(p, Eye::left, 100), -91.7617237008872, 76.1723700887199, -94.4233206590621,
                94.4233206590621);
  CHECK(lens_center_uv(p, Eye::left).x == Approx(1 - 60 / 132.5).epsilon(1e-14));
}

TEST_CASE("the thin lens gives d = 1560 mm and M = 40 for the View-Master") {
  const Magnifier m = thin_lens_magnifier(40, 39, 18);
  CHECK(m.image_distance_mm == Approx(1560).epsilon(1e-14));
  CHECK(m.magnification == Approx(40).epsilon(1e-14));
  CHECK(m.eye_to_image_mm == Approx(1578).epsilon(1e-14));
}

TEST_CASE("the thin lens near its focal length stays finite or is reported") {
  const Magnifier near = thin_lens_magnifier(40, 39.999, 18);
  CHECK(std::isfinite(near.image_distance_mm));
  CHECK(near.image_distance_mm == Approx(1599960).epsilon(1e-9));  // 40·39.999/0.001
  CHECK(near.magnification == Approx(40000).epsilon(1e-9));
  CHECK_THROWS_WITH(thin_lens_magnifier(40, 40, 18),
                    "lens_to_panel_mm (40) must be less than focal_length_mm (40): the virtual image would be "
                    "at infinity");
  CHECK_THROWS_WITH(thin_lens_magnifier(40, 40.001, 18),
                    Catch::Contains("lens_to_panel_mm (40.001) must be less than focal_length_mm (40)"));
  CHECK_THROWS_AS(thin_lens_magnifier(0, 39, 18), InputError);
  CHECK_THROWS_AS(thin_lens_magnifier(40, 39, -1), InputError);
  const Magnifier edge = thin_lens_magnifier(40, std::nextafter(40.0, 0.0), 18);  // the last d' below f
  CHECK(std::isfinite(edge.image_distance_mm));
  CHECK(std::isfinite(edge.magnification));
}

TEST_CASE("look_at is R times T(-e) and rejects a degenerate camera") {
  const glm::dmat4 v = look_at({10, 20, 30}, {10, 20, -100}, {0, 1, 0});  // no rotation: just T(-e)
  const glm::dvec4 o = v * glm::dvec4(10, 20, 30, 1);
  CHECK(glm::length(glm::dvec3(o)) == Approx(0).margin(1e-12));
  const glm::dvec4 ahead = v * glm::dvec4(10, 20, 0, 1);
  CHECK(ahead.z == Approx(-30).epsilon(1e-14));
  const glm::dvec4 right = look_at({0, 0, 0}, {1, 0, 0}, {0, 1, 0}) * glm::dvec4(0, 0, 1, 1);  // looking down +x
  CHECK(right.x == Approx(1).epsilon(1e-14));
  CHECK_THROWS_AS(look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}), InputError);
  CHECK_THROWS_AS(look_at({0, 0, 0}, {0, 5, 0}, {0, 1, 0}), InputError);
}

TEST_CASE("a point at any depth lands on the same image row in both eyes and toe-in would not") {
  // Head 1.6 m up, yawed 45 degrees: forward (1, 0, -1)/sqrt2, right (1, 0, 1)/sqrt2, up y.
  const glm::dvec3 e(0, 1600, 0), fwd = glm::normalize(glm::dvec3(1, 0, -1)), side = glm::normalize(glm::dvec3(1, 0, 1));
  const glm::dmat4 head = look_at(e, e + fwd, {0, 1, 0});
  for (const DisplayProfile& p : {hand_desktop(), viewmaster()}) {
    const double far = 2e6;
    const glm::dmat4 pl = vulkan_projection(eye_frustum(p, Eye::left, 10), far, DepthMode::reversed) *
                          eye_view(head, Eye::left, p.ipd_mm);
    const glm::dmat4 pr = vulkan_projection(eye_frustum(p, Eye::right, 10), far, DepthMode::reversed) *
                          eye_view(head, Eye::right, p.ipd_mm);
    for (double z : {200.0, 600.0, 5e3, 1e5, 1e6})
      for (double y : {-0.3, 0.0, 0.25}) {
        const glm::dvec3 w = e + z * fwd + 0.4 * z * side + y * z * glm::dvec3(0, 1, 0);
        const glm::dvec3 a = ndc(pl, w), b = ndc(pr, w);
        INFO("z " << z << " y " << y);
        CHECK(a.y == Approx(b.y).margin(1e-12));
        CHECK(a.z == Approx(b.z).epsilon(1e-12));  // same axial depth: parallel axes
        if (z != 600) CHECK(a.x != Approx(b.x).margin(1e-9));  // disparity, except on the desktop's screen plane
      }
  }
  // Toe-in: each eye turned 3 degrees toward the middle. An off-centre point now has vertical parallax.
  const DisplayProfile p = hand_desktop();
  const glm::dmat4 proj = vulkan_projection(eye_frustum(p, Eye::mono, 10), 1e6, DepthMode::reversed);
  const double a = 3.0 * std::numbers::pi / 180;
  const glm::dmat4 tl = proj * glm::rotate(glm::dmat4(1), -a, {0, 1, 0}) * eye_view(head, Eye::left, 64);
  const glm::dmat4 tr = proj * glm::rotate(glm::dmat4(1), a, {0, 1, 0}) * eye_view(head, Eye::right, 64);
  const glm::dvec3 w = e + 600.0 * fwd + 240.0 * side + 150.0 * glm::dvec3(0, 1, 0);
  CHECK(std::abs(ndc(tl, w).y - ndc(tr, w).y) > 1e-3);
}

TEST_CASE("IPD 0 gives identical eyes") {
  DisplayProfile p = hand_desktop();
  p.ipd_mm = 0;
  const glm::dmat4 head = look_at({5, 6, 7}, {100, -20, -500}, {0, 1, 0});
  const glm::dmat4 l = vulkan_projection(eye_frustum(p, Eye::left, 100), 1e5, DepthMode::reversed) *
                       eye_view(head, Eye::left, p.ipd_mm);
  const glm::dmat4 r = vulkan_projection(eye_frustum(p, Eye::right, 100), 1e5, DepthMode::reversed) *
                       eye_view(head, Eye::right, p.ipd_mm);
  CHECK(l == r);
  CHECK(eye_view(head, Eye::left, 0) == head);
  CHECK(lens_center_uv(p, Eye::left) == lens_center_uv(p, Eye::right));
}

TEST_CASE("the projection maps the frustum corners to NDC corners with y down and depth per mode") {
  const Frustum f{-40, 60, -30, 20, 100};
  const double far = 10000, k = far / 100;
  struct Case {
    DepthMode mode;
    double near_d, far_d, mid_d;  // mid: z = 200; standard 10000·100/(200·9900), reversed 100·9800/(200·9900)
  };
  for (const Case& c : {Case{DepthMode::standard, 0, 1, 0.50505050505050505},
                        Case{DepthMode::reversed, 1, 0, 0.49494949494949495},
                        Case{DepthMode::reversed_infinite, 1, 0.01, 0.5}}) {
    INFO(depth_mode_name(c.mode));
    const glm::dmat4 m = vulkan_projection(f, far, c.mode);
    const glm::dvec3 bl = ndc(m, {-40, -30, -100}), tr = ndc(m, {60, 20, -100});
    CHECK(bl.x == Approx(-1).epsilon(1e-14));
    CHECK(bl.y == Approx(1).epsilon(1e-14));  // the bottom of the frustum is NDC y = +1 in Vulkan
    CHECK(tr.x == Approx(1).epsilon(1e-14));
    CHECK(tr.y == Approx(-1).epsilon(1e-14));
    CHECK(bl.z == Approx(c.near_d).margin(1e-14));
    const glm::dvec3 far_tl = ndc(m, {-40 * k, 20 * k, -far});
    CHECK(far_tl.x == Approx(-1).epsilon(1e-12));
    CHECK(far_tl.y == Approx(-1).epsilon(1e-12));
    CHECK(far_tl.z == Approx(c.far_d).margin(1e-12));
    CHECK(ndc(m, {0, 0, -200}).z == Approx(c.mid_d).epsilon(1e-14));
    CHECK(depth_from_view(200, 100, far, c.mode) == Approx(c.mid_d).epsilon(1e-14));
    CHECK(view_from_depth(c.mid_d, 100, far, c.mode) == Approx(200).epsilon(1e-13));
  }
  CHECK_THROWS_WITH(vulkan_projection(f, 50, DepthMode::reversed),
                    Catch::Contains("must be finite and beyond the near plane"));  // far before near
  const Frustum inverted{40, -40, -20, 20, 100};
  CHECK_THROWS_WITH(vulkan_projection(inverted, 1000, DepthMode::reversed), Catch::Contains("the frustum is empty"));
  CHECK_NOTHROW(vulkan_projection(f, std::numeric_limits<double>::infinity(), DepthMode::reversed_infinite));
}

TEST_CASE("float32 depth round trips: reversed-Z keeps 1e-6 from 1 mm to 1e9 mm and standard-Z does not") {
  const double n = 1, far = 1e9;
  auto max_error = [&](DepthMode mode, double z_lo, double z_hi) {
    double worst = 0;
    const int steps = 4000;
    for (int i = 0; i <= steps; ++i) {
      const double z = z_lo * std::pow(z_hi / z_lo, double(i) / steps);
      const float d32 = static_cast<float>(depth_from_view(z, n, far, mode));  // what a D32 buffer stores
      const double back = view_from_depth(double(d32), n, far, mode);
      worst = std::max(worst, std::abs(back - z) / z);
    }
    return worst;
  };
  const double reversed = max_error(DepthMode::reversed, 1, 1e9);
  const double infinite = max_error(DepthMode::reversed_infinite, 1, 1e9);
  const double standard = max_error(DepthMode::standard, 1, 1e9);
  const double standard_far = max_error(DepthMode::standard, 1e8, 1e9);
  const double standard_1m = max_error(DepthMode::standard, 900, 1100);
  WARN("float32 max relative depth error over z in [1, 1e9] mm (near 1, far 1e9): reversed " << reversed
       << ", reversed_infinite " << infinite << ", standard " << standard << " (z in [1e8, 1e9]: " << standard_far
       << "; z near 1 m: " << standard_1m << ")");
  CHECK(reversed < 1e-6);
  CHECK(infinite < 1e-6);
  CHECK(standard > 1e-3);
  CHECK(standard_far > 1e-3);
}
