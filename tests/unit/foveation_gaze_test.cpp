// Foveation layers that follow a moving gaze (optics::move_gaze, max_render_px) against the planner's own rules.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "optics/foveation.hpp"
#include "passes/foveated_raster/layers.hpp"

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

TEST_CASE("hidden_texels holds only texels that every reader takes at the finer layer's full weight") {
  // Brute force over display positions: a position filters the coarse texels floor(t) and floor(t) + 1,
  // t = (p - x0)·render/extent - 1/2 (the composite's and the layer readers' mapping), and takes the finer layer at
  // full weight only blend_px or more inside its square. No hidden texel may be filtered anywhere else.
  for (const auto& [gx, gy] : {std::pair{960.0, 540.0}, std::pair{300.0, 200.0}, std::pair{1900.0, 60.0}}) {
    const FoveationPlan plan = move_gaze(plan_foveation(desktop(960, 540), AcuityModel{}, three_layers()),
                                         desktop(gx, gy));
    REQUIRE(plan.layers.size() == 3);
    for (const double blend : {0.0, 16.0, 40.0})
      for (size_t i = 1; i < plan.layers.size(); ++i) {
        const LayerPlan &c = plan.layers[i], &f = plan.layers[i - 1];
        const TexelRect h = hidden_texels(c, f, blend);
        INFO("gaze " << gx << "," << gy << ", blend " << blend << ", layer " << i << ": hidden [" << h.x0 << ", " << h.x1
                     << ") x [" << h.y0 << ", " << h.y1 << ")");
        auto check_axis = [&](int c0, int c1, unsigned render, int f0, int f1, int h0, int h1) {
          const double scale = double(render) / (c1 - c0);
          size_t bad = 0;
          for (double p = c0; p < c1; p += 0.125) {
            const int k = int(std::floor((p - c0) * scale - 0.5));
            const bool reads_hidden = (k >= h0 && k < h1) || (k + 1 >= h0 && k + 1 < h1);
            const bool full_weight = p >= f0 + blend && p <= f1 - blend;
            bad += reads_hidden && !full_weight;
          }
          CHECK(bad == 0);
          // Not needlessly small: within 3 texels on each side of the exact bound (one is the margin).
          const double exact = ((f1 - blend) - (f0 + blend)) * scale - 2;
          if (exact > 8) CHECK(double(h1 - h0) >= exact - 6);
        };
        if (h.empty()) {
          // Only when the finer square's full-weight part is at most a few coarse texels wide.
          const double sx = double(c.render_px.width) / (c.x1 - c.x0);
          CHECK(std::min(f.x1 - f.x0, f.y1 - f.y0) - 2 * blend <= 8 / sx);
          continue;
        }
        check_axis(c.x0, c.x1, c.render_px.width, f.x0, f.x1, h.x0, h.x1);
        check_axis(c.y0, c.y1, c.render_px.height, f.y0, f.y1, h.y0, h.y1);
      }
  }
}

TEST_CASE("a register-blocked row's texel bounds hold the texel every pixel takes, at any square and phase") {
  // shaders/upsample_row.glsl in float32, by brute force: for a layer of sampling factor s over a square of e
  // pixels rendered at render_size(e, s) texels, every row of 8 pixels starting at any pixel of the square takes
  // for pixel k the texel floor(tx_k) - first, which must lie in the shader's bounds lo_k .. hi_k (0 .. 0 for the
  // first pixel), with its right neighbour and the bounds inside the window (passes::upsample_row). The bounds are
  // for a range of square widths: the readers' (8 px and up), an inner layer's in the composite (64 px and up),
  // each tested to 400 px, and the outermost layer's (the image's width alone).
  struct Range {
    int e_min, e_max;
    bool tested_to_max;  // else up to 400, the squares a test can reach in its time
  };
  long long rows = 0, outside = 0;
  std::string first_outside;
  for (const Range range : {Range{8, 16384, false}, Range{64, 1920, false}, Range{1920, 1920, true},
                            Range{1000, 1000, true}, Range{9000, 9000, true}})
    for (const double s : {1.1, 1.5, 2.0, 2.23, 3.0, 4.8, 5.09, 7.9, 12.35, 16.0}) {
      const passes::UpsampleRow u = passes::upsample_row(s, range.e_min, range.e_max);
      const int last = range.tested_to_max ? range.e_max : std::min(range.e_max, 400);
      if (range.e_min == range.e_max) CHECK(u.texels_min == u.texels_max);  // the outermost layer: one value
      for (int e = range.e_min; e <= last; ++e) {
        const float scale = float(optics::detail::render_size(e, s)) / float(e);
        CHECK(scale >= u.texels_min);
        CHECK(scale <= u.texels_max);
        for (int x0 = 0; x0 < e; x0 += e > 1000 ? 7 : 1) {
          ++rows;
          const int first = int(std::floor((float(x0) + 0.5f) * scale - 0.5f));
          for (int k = 0; k < 8; ++k) {
            const int i = int(std::floor((float(x0 + k) + 0.5f) * scale - 0.5f)) - first;
            const int lo = k == 0 ? 0 : int(std::floor(float(k) * u.texels_min - 0.01f));
            const int hi = k == 0 ? 0 : int(std::floor(float(k) * u.texels_max + 0.01f)) + 1;
            if (i >= lo && i <= hi && i + 1 <= u.window - 1 && hi + 1 <= u.window - 1) continue;
            if (outside++ == 0)
              first_outside = "s " + std::to_string(s) + ", square " + std::to_string(e) + " px, row from " +
                              std::to_string(x0) + ", pixel " + std::to_string(k) + ": texel " + std::to_string(i) +
                              ", bounds " + std::to_string(lo) + ".." + std::to_string(hi) + ", window " +
                              std::to_string(u.window);
          }
        }
      }
    }
  INFO(outside << " pixels outside their bounds; the first: " << first_outside);
  CHECK(rows > 1500000);
  CHECK(outside == 0);
}

TEST_CASE("a register-blocked row's bounds need at least one square width") {
  // A range with no width in it has no bounds: asked for one (a composite over an image narrower than the widths it
  // upsamples blocked), upsample_row refuses rather than return an empty window.
  CHECK_THROWS_AS(passes::upsample_row(2.0, 64, 63), std::logic_error);
  CHECK_THROWS_AS(passes::upsample_row(2.0, 0, 8), std::logic_error);
  CHECK(passes::upsample_row(2.0, 64, 64).texels_min == 0.5f);  // ceil(64 / 2) / 64
}
