// The distort pass against a CPU evaluation of the same model (engine/optics/distortion, bilinear both sides), on
// lavapipe with validation.
#include <catch2/catch.hpp>

#include <cmath>

#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "optics/stereo.hpp"

using namespace vrg;

namespace {

constexpr uint32_t EW = 160, EH = 200;  // one eye; the panel is 320x200

std::string distort_graph(const std::string& profile) {
  return "vrgraph: 1\ndisplay: " + profile + "\ninputs: {l: {format: rgba32f}, r: {format: rgba32f}}\npasses:\n"
         "  - {name: d, type: distort, in: {left: l, right: r}, out: {dst: panel}}\noutputs: [panel]\n";
}

const std::vector<std::string> kSmallPanel{"display.resolution=[320,200]"};

double bilinear(const io::ImageF& img, double x, double y, int c) {
  if (x < 0 || y < 0 || x > img.width || y > img.height) return 0;
  const double tx = x - 0.5, ty = y - 0.5;
  const int ix = int(std::floor(tx)), iy = int(std::floor(ty));
  const double fx = tx - ix, fy = ty - iy;
  auto at = [&](int px, int py) {
    return double(img.at(uint32_t(std::clamp(px, 0, int(img.width) - 1)), uint32_t(std::clamp(py, 0, int(img.height) - 1)), c));
  };
  return (at(ix, iy) * (1 - fx) + at(ix + 1, iy) * fx) * (1 - fy) + (at(ix, iy + 1) * (1 - fx) + at(ix + 1, iy + 1) * fx) * fy;
}

io::ImageF grid_image() {
  io::ImageF g = io::ImageF::filled(EW, EH, 4, 0.0f);
  for (uint32_t y = 0; y < EH; ++y)
    for (uint32_t x = 0; x < EW; ++x) {
      const float v = (x % 16 < 2 || y % 16 < 2) ? 1.0f : 0.0f;
      for (int c = 0; c < 3; ++c) g.at(x, y, c) = v;
      g.at(x, y, 3) = 1.0f;
    }
  return g;
}

optics::DisplayProfile profile(const std::string& name) {
  Diagnostics d;
  auto p = optics::load_profile(name, graph::default_config_dirs(), {{"resolution", YAML::Load("[320, 200]"), {}}}, d);
  REQUIRE(p);
  return *p;
}

}  // namespace

TEST_CASE("distort with zero coefficients and unit aberration passes the eye images through") {
  const io::ImageF l = test::random_image(EW, EH, 4, 61), r = test::random_image(EW, EH, 4, 62);
  std::vector<std::string> sets = kSmallPanel;
  sets.push_back("display.distortion.model=polynomial");
  sets.push_back("display.distortion.coefficients=[0, 0]");
  sets.push_back("display.distortion.aberration=[1, 1, 1]");
  const io::ImageF panel = test::run_graph(distort_graph("rift_dk1"), {{"l", l}, {"r", r}}, 1, sets).at("panel");
  REQUIRE(panel.width == 2 * EW);
  size_t same = 0;
  for (uint32_t y = 0; y < EH; ++y)
    for (uint32_t x = 0; x < EW; ++x)
      for (int c = 0; c < 3; ++c) {
        same += panel.at(x, y, c) == l.at(x, y, c);
        same += panel.at(EW + x, y, c) == r.at(x, y, c);
      }
  CHECK(same == size_t(2 * EW * EH * 3));
}

TEST_CASE("distort matches a CPU evaluation of the model for Cardboard and the Rift DK1") {
  for (const std::string name : {"cardboard_v1", "rift_dk1"}) {
    const optics::DisplayProfile p = profile(name);
    const optics::LensWarp w = optics::lens_warp(p);
    const io::ImageF g = grid_image();
    const io::ImageF panel = test::run_graph(distort_graph(name), {{"l", g}, {"r", g}}, 1, kSmallPanel).at("panel");
    const double px_to_r = p.width_mm / double(2 * EW) / w.radius_scale_mm;
    double worst = 0;
    for (int eye = 0; eye < 2; ++eye) {
      const glm::dvec2 c = optics::lens_center_uv(p, eye == 0 ? optics::Eye::left : optics::Eye::right);
      const double cx = c.x * EW, cy = c.y * EH;
      for (uint32_t y = 0; y < EH; ++y)
        for (uint32_t x = 0; x < EW; ++x) {
          const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, r = std::hypot(dx, dy) * px_to_r;
          for (int ch = 0; ch < 3; ++ch) {
            // warped_radius = s_c·r·g(r): the sample lies along the same ray at that radius.
            const double k = r > 0 ? optics::warped_radius(w, r, ch) / r : w.channel_scale[size_t(ch)];
            const double ref = bilinear(g, cx + dx * k, cy + dy * k, ch);
            worst = std::max(worst, std::fabs(ref - panel.at(uint32_t(eye * EW) + x, y, ch)));
          }
        }
    }
    INFO(name << ": max abs error " << worst);
    CHECK(worst < 1e-3);  // float positions against double move a grid edge by ~1e-4 px; rgba16f storage rounds
  }
}

TEST_CASE("chromatic aberration splits a grid line by the signs of the channel scales") {
  // Rift DK1: s_R = 0.985 < 1 < s_B = 1.015. Red samples nearer the centre, so content appears farther out in red.
  // A vertical line placed where green shows it 6 px inside the edge of the eye's field, on the lens centre's row,
  // where the split is widest.
  const optics::DisplayProfile p = profile("rift_dk1");
  const optics::LensWarp w = optics::lens_warp(p);
  const double px_to_r = p.width_mm / double(2 * EW) / w.radius_scale_mm;
  const glm::dvec2 c = optics::lens_center_uv(p, optics::Eye::left);
  const double cx = c.x * EW;
  const int cy = int(c.y * EH);
  const double edge_r = (EW - cx - 6) * px_to_r;                      // panel radius 6 px inside the edge
  const int lx = int(std::lround(cx + optics::warped_radius(w, edge_r, 1) / px_to_r));  // eye pixels lx-1, lx
  io::ImageF g = io::ImageF::filled(EW, EH, 4, 0.0f);
  for (uint32_t y = 0; y < EH; ++y)
    for (uint32_t x = 0; x < EW; ++x) {
      const bool line = int(x) == lx - 1 || int(x) == lx;
      for (int ch = 0; ch < 3; ++ch) g.at(x, y, ch) = line ? 1.0f : 0.0f;
      g.at(x, y, 3) = 1.0f;
    }
  const io::ImageF panel = test::run_graph(distort_graph("rift_dk1"), {{"l", g}, {"r", g}}, 1, kSmallPanel).at("panel");
  double centroid[3] = {0, 0, 0};
  for (int ch = 0; ch < 3; ++ch) {
    double sum = 0, weight = 0;
    for (uint32_t x = uint32_t(cx) + 3; x < EW; ++x) {
      const double v = panel.at(x, uint32_t(cy), ch);
      sum += v * (x + 0.5);  // pixel centres
      weight += v;
    }
    REQUIRE(weight > 0);
    centroid[ch] = sum / weight;
  }
  INFO("line centroid along the lens centre's row: R " << centroid[0] << ", G " << centroid[1] << ", B " << centroid[2]);
  CHECK(centroid[0] > centroid[1]);
  CHECK(centroid[1] > centroid[2]);
  // Channel c samples at s_c·r·g(r), so its copy of the line lies at the r with r·g(r) = line radius / s_c.
  const double line_r = (lx - cx) * px_to_r;  // the line's centre (between pixels lx-1 and lx), model units
  for (int ch = 0; ch < 3; ++ch) {
    const double expected = cx + optics::unwarp_radius(w, line_r / w.channel_scale[size_t(ch)]) / px_to_r;
    INFO("channel " << ch << " centroid " << centroid[ch] << ", expected " << expected);
    CHECK(std::fabs(centroid[ch] - expected) < 0.25);
  }
  // And the split is the size the factors imply: R − B within a quarter pixel of the predicted split.
  const double split = (optics::unwarp_radius(w, line_r / w.channel_scale[0]) -
                        optics::unwarp_radius(w, line_r / w.channel_scale[2])) / px_to_r;
  INFO("R - B split " << centroid[0] - centroid[2] << " px, predicted " << split);
  CHECK(split > 1.0);  // at the edge of the field the channels lie more than a pixel apart
  CHECK(std::fabs((centroid[0] - centroid[2]) - split) < 0.25);
}

TEST_CASE("the distortion LUT converges to the analytic warp as it grows and is built once") {
  const io::ImageF g = grid_image();
  const auto analytic = test::run_graph(distort_graph("rift_dk1"), {{"l", g}, {"r", g}}, 1, kSmallPanel).at("panel");
  double previous = 1e9;
  for (int n : {8, 32, 128}) {
    std::vector<std::string> sets = kSmallPanel;
    sets.push_back("d.method=lut");
    sets.push_back("d.lut_size=" + std::to_string(n));
    // Three frames: the LUT (a history image) is written on the first and only read after it.
    const auto lut = test::run_graph(distort_graph("rift_dk1"), {{"l", g}, {"r", g}}, 3, sets).at("panel");
    double sum = 0;
    for (size_t i = 0; i < lut.data.size(); ++i) sum += std::fabs(lut.data[i] - analytic.data[i]);
    const double mean = sum / double(lut.data.size());
    INFO("LUT " << n << "x" << n << ": mean abs difference from analytic " << mean);
    CHECK(mean < previous);
    previous = mean;
  }
  CHECK(previous < 0.01);
}

TEST_CASE("the distortion mesh matches a CPU interpolation of the same mesh and converges to the analytic warp") {
  const optics::DisplayProfile p = profile("rift_dk1");
  const optics::LensWarp w = optics::lens_warp(p);
  const double px_to_r = p.width_mm / double(2 * EW) / w.radius_scale_mm;
  const io::ImageF g = grid_image();
  const auto analytic = test::run_graph(distort_graph("rift_dk1"), {{"l", g}, {"r", g}}, 1, kSmallPanel).at("panel");
  double previous = 1e9;
  for (int n : {8, 32, 128}) {
    std::vector<std::string> sets = kSmallPanel;
    sets.push_back("d.method=mesh");
    sets.push_back("d.mesh_size=" + std::to_string(n));
    const auto mesh = test::run_graph(distort_graph("rift_dk1"), {{"l", g}, {"r", g}}, 1, sets).at("panel");
    // Reference: the grid points' sample positions from the model, interpolated linearly over the same two
    // triangles per cell (split along the diagonal from (i+1, j) to (i, j+1)), then bilinear sampling.
    double worst = 0, sum = 0;
    for (int eye = 0; eye < 2; ++eye) {
      const glm::dvec2 c = optics::lens_center_uv(p, eye == 0 ? optics::Eye::left : optics::Eye::right);
      const glm::dvec2 centre{c.x * EW, c.y * EH};
      const glm::dvec2 cell{double(EW) / (n - 1), double(EH) / (n - 1)};
      for (uint32_t y = 0; y < EH; ++y)
        for (uint32_t x = 0; x < EW; ++x) {
          const glm::dvec2 t = (glm::dvec2(x, y) + 0.5) / cell;
          const int i = std::min(int(t.x), n - 2), j = std::min(int(t.y), n - 2);
          const double u = t.x - i, v = t.y - j;
          for (int ch = 0; ch < 3; ++ch) {
            auto at = [&](int a, int b) { return optics::warped_sample_px(w, centre, px_to_r, glm::dvec2(a, b) * cell, ch); };
            const glm::dvec2 s = u + v <= 1 ? at(i, j) + u * (at(i + 1, j) - at(i, j)) + v * (at(i, j + 1) - at(i, j))
                                            : at(i + 1, j + 1) + (1 - u) * (at(i, j + 1) - at(i + 1, j + 1)) +
                                                  (1 - v) * (at(i + 1, j) - at(i + 1, j + 1));
            const double got = mesh.at(uint32_t(eye) * EW + x, y, ch);
            worst = std::max(worst, std::fabs(bilinear(g, s.x, s.y, ch) - got));
            sum += std::fabs(got - analytic.at(uint32_t(eye) * EW + x, y, ch));
          }
        }
    }
    const double mean = sum / double(2 * EW * EH * 3);
    INFO("mesh " << n << "x" << n << ": max abs error against the CPU mesh " << worst << ", mean abs from analytic "
                 << mean);
    CHECK(worst < 1e-3);  // float attribute interpolation by the rasterizer, and rgba16f storage
    CHECK(mean < previous);
    previous = mean;
  }
  CHECK(previous < 0.01);
}

TEST_CASE("distort reads eye images rendered for the distortion target at the positions the model gives") {
  // Eye images of the render target's size whose value is a linear ramp of the viewport position each rendered
  // pixel shows, v = origin + (i + 0.5)/scale. Bilinear sampling reproduces a linear function exactly, so channel c
  // of panel pixel p must read the ramp at the model's sample position for p (warped_sample_px).
  for (const std::string name : {"cardboard_v1", "rift_dk1"}) {
    const optics::DisplayProfile p = profile(name);
    const optics::LensWarp w = optics::lens_warp(p);
    const optics::DistortionTarget t = optics::distortion_target(p, w, optics::Eye::left);
    const glm::dvec2 origin{t.x0, t.y0}, span{t.x1 - t.x0, t.y1 - t.y0};
    auto ramp = [&](glm::dvec2 v, int c) {  // in [0, 1] over the target's field
      const glm::dvec2 u = (v - origin) / span;
      return c == 0 ? u.x : c == 1 ? u.y : 0.25 + 0.5 * u.x * 0.5 + 0.25 * u.y;
    };
    io::ImageF eye = io::ImageF::filled(t.size.width, t.size.height, 4, 1.0f);
    for (uint32_t y = 0; y < t.size.height; ++y)
      for (uint32_t x = 0; x < t.size.width; ++x)
        for (int c = 0; c < 3; ++c)
          eye.at(x, y, c) = float(ramp(origin + (glm::dvec2(x, y) + 0.5) / glm::dvec2(t.size.width, t.size.height) * span, c));
    std::vector<std::string> sets = kSmallPanel;
    sets.push_back("d.target=distortion");
    const auto panel = test::run_graph(distort_graph(name), {{"l", eye}, {"r", eye}}, 1, sets).at("panel");
    REQUIRE(panel.width == 2 * EW);
    const double px_to_r = p.width_mm / double(2 * EW) / w.radius_scale_mm;
    const glm::dvec2 c = optics::lens_center_uv(p, optics::Eye::left);
    const glm::dvec2 centre{c.x * EW, c.y * EH};
    double worst = 0;
    int checked = 0;
    for (uint32_t y = 0; y < EH; ++y)
      for (uint32_t x = 0; x < EW; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          const glm::dvec2 s = optics::warped_sample_px(w, centre, px_to_r, glm::dvec2(x, y) + 0.5, ch);
          // Inside the field by more than a rendered pixel (the border clamps, and outside is black).
          const glm::dvec2 m = (s - origin) / span * glm::dvec2(t.size.width, t.size.height);
          if (m.x < 1 || m.y < 1 || m.x > t.size.width - 1 || m.y > t.size.height - 1) continue;
          worst = std::max(worst, std::fabs(panel.at(x, y, ch) - ramp(s, ch)));
          ++checked;
        }
    INFO(name << ": max abs error " << worst << " over " << checked << " samples");
    CHECK(checked > int(EW * EH * 3) * 9 / 10);
    CHECK(worst < 1e-3);  // float positions, and one rgba16f store of values in [0, 1]
  }
}
