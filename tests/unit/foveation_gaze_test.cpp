// Foveation layers that follow a moving gaze (optics::move_gaze, max_render_px) against the planner's own rules.
#include <catch2/catch.hpp>

#include <cmath>

#include "optics/foveation.hpp"

using namespace vrg;
using namespace vrg::optics;

namespace {

// Guenter's desktop: a 1920x1080 panel 510 mm wide seen from 590 mm.
FoveationGeometry desktop(double gx, double gy) {
  FoveationGeometry g;
  g.display_px = {1920, 1080};
  g.pixel_pitch_mm = 510.0 / 1920;
  g.viewer_distance_mm = 590;
  g.gaze_x_px = gx;
  g.gaze_y_px = gy;
  return g;
}

PlanOptions three_layers() {
  PlanOptions o;
  o.sampling_factors = {1, 2, 4};
  return o;
}

}  // namespace

TEST_CASE("a plan moved to its own gaze is the plan itself") {
  const FoveationGeometry g = desktop(700, 400);
  const FoveationPlan rest = plan_foveation(g, AcuityModel{}, three_layers());
  const FoveationPlan moved = move_gaze(rest, g);
  REQUIRE(moved.layers.size() == rest.layers.size());
  for (size_t i = 0; i < rest.layers.size(); ++i) {
    CHECK(moved.layers[i].x0 == rest.layers[i].x0);
    CHECK(moved.layers[i].y1 == rest.layers[i].y1);
    CHECK(moved.layers[i].render_px == rest.layers[i].render_px);
  }
  CHECK(moved.rendered_pixels == rest.rendered_pixels);
}

TEST_CASE("moved squares centre on the new gaze at their half-size and fit their allocation") {
  const FoveationPlan rest = plan_foveation(desktop(960, 540), AcuityModel{}, three_layers());
  for (double gx = -100; gx <= 2020; gx += 97.3)
    for (double gy = -50; gy <= 1130; gy += 61.7) {
      const FoveationGeometry g = desktop(gx, gy);
      const FoveationPlan p = move_gaze(rest, g);
      for (size_t i = 0; i + 1 < p.layers.size(); ++i) {
        const LayerPlan& l = p.layers[i];
        // The rule: [gaze - r, gaze + r] rounded outward, clipped; r = d·tan(e)/p in closed form.
        const double r = 590 * std::tan(l.eccentricity_deg * M_PI / 180) / (510.0 / 1920);
        const int x0 = int(std::clamp(std::floor(gx - r), 0.0, 1920.0)), x1 = int(std::clamp(std::ceil(gx + r), 0.0, 1920.0));
        if (x1 <= x0) {
          CHECK(l.empty());
          CHECK(l.render_px.pixels() == 0);
          continue;
        }
        CHECK(l.x0 == x0);
        CHECK(l.x1 == x1);
        const Extent most = max_render_px(g, l);
        CHECK(l.render_px.width <= most.width);
        CHECK(l.render_px.height <= most.height);
      }
      CHECK(p.layers.back().render_px == rest.layers.back().render_px);  // the outer layer covers the display
    }
}

TEST_CASE("the allocation of a layer is one pixel more than its diameter, capped by the display") {
  const FoveationPlan rest = plan_foveation(desktop(960, 540), AcuityModel{}, three_layers());
  const LayerPlan& fovea = rest.layers[0];
  const double r = square_half_size_px(desktop(960, 540), fovea.eccentricity_deg);
  const Extent most = max_render_px(desktop(960, 540), fovea);
  CHECK(most.width == uint32_t(std::ceil(2 * r) + 1));
  const LayerPlan& outer = rest.layers.back();
  CHECK(max_render_px(desktop(960, 540), outer) == outer.render_px);
}
