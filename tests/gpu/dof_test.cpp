// The dof pass against docs/dof.md and a CPU disc blur, on lavapipe with validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "../support/reference.hpp"
#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "optics/display.hpp"
#include "optics/dof.hpp"
#include "optics/profile.hpp"

using namespace vrg;

namespace {

constexpr uint32_t W = 96, H = 64;

std::string dof_graph(const std::string& params) {
  return "vrgraph: 1\ndisplay: guenter_1080p_590mm\ninputs: {color: {format: rgba32f}, z: z}\npasses:\n"
         "  - {name: d, type: dof, in: {color: color, depth: z}, out: {dst: out}, params: {" + params +
         "}}\noutputs: [out]\n";
}

io::ImageF run(const std::string& params, const io::ImageF& color, const io::ImageF& z) {
  return test::run_graph(dof_graph(params), {{"color", color}, {"z", z}}).at("out");
}

double coc_px(double pupil, double focus, double z) {
  Diagnostics d;
  const auto p = optics::load_profile("guenter_1080p_590mm", graph::default_config_dirs(), d);
  REQUIRE(p);
  const optics::PixelView v = optics::pixel_view(*p);
  return optics::coc_radius_px(pupil, focus, z, v.distance_mm, v.pitch_mm);
}

}  // namespace

TEST_CASE("dof leaves an image at the focus distance and an image seen through pupil 0 unchanged") {
  const io::ImageF color = test::random_image(W, H, 4, 41);
  io::ImageF z = io::ImageF::filled(W, H, 1, 800.0f);
  CHECK(run("focus_mm: 800, pupil_mm: 4", color, z).data == color.data);
  for (uint32_t i = 0; i < W * H; ++i) z.data[i] = 300.0f + float(i % 97) * 10.0f;  // any depths
  CHECK(run("focus_mm: 800, pupil_mm: 0", color, z).data == color.data);
}

TEST_CASE("dof blurs a fronto-parallel plane like a CPU disc of the formula's radius") {
  const double focus = 600, plane = 1200;
  const double c = coc_px(4, focus, plane);  // 0.5·A·|1/z − 1/d_f|·D/p
  INFO("circle of confusion radius " << c << " px");
  REQUIRE(c > 2);
  REQUIRE(c < 11);
  const io::ImageF color = test::random_image(W, H, 4, 43);
  const io::ImageF z = io::ImageF::filled(W, H, 1, float(plane));
  // Reference, in double: every in-image pixel at distance d <= c + 0.5 with coverage clamp(c − d + 0.5, 0, 1),
  // equal weights.
  io::ImageF ref = io::ImageF::filled(W, H, 4, 0.0f);
  std::vector<double> exact(size_t(W) * H * 4);
  const int r = int(std::ceil(c));
  for (int y = 0; y < int(H); ++y)
    for (int x = 0; x < int(W); ++x)
      for (int ch = 0; ch < 4; ++ch) {
        double sum = 0, total = 0;
        for (int dy = -r - 1; dy <= r + 1; ++dy)
          for (int dx = -r - 1; dx <= r + 1; ++dx) {
            const int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= int(W) || qy >= int(H)) continue;
            const double d = std::sqrt(double(dx * dx + dy * dy));
            const double cov = (dx == 0 && dy == 0) ? 1.0 : std::clamp(c - d + 0.5, 0.0, 1.0);
            sum += cov * color.at(uint32_t(qx), uint32_t(qy), ch);
            total += cov;
          }
        exact[(size_t(y) * W + size_t(x)) * 4 + size_t(ch)] = sum / total;
      }
  SECTION("rgba16f output") {
    const io::ImageF out = run("focus_mm: 600, pupil_mm: 4, samples: disc", color, z);
    double worst = 0;
    for (size_t i = 0; i < exact.size(); ++i)
      worst = std::max(worst, std::fabs(out.data[i] - exact[i]) / test::half_ulp(exact[i]));
    INFO("max error " << worst << " half ulp");
    CHECK(worst <= 2.0);  // float accumulation (radius-independent weights cancel) and one rgba16f store
  }
  SECTION("rgba32f output, the tradeoff reference") {
    const io::ImageF out = run("focus_mm: 600, pupil_mm: 4, samples: disc, output_format: rgba32f", color, z);
    double worst = 0;
    for (size_t i = 0; i < exact.size(); ++i) worst = std::max(worst, std::fabs(out.data[i] - exact[i]));
    INFO("max abs error " << worst);
    // About 50 float32 products summed and one division, on values in [0, 1]: a few float ulps of 1.
    CHECK(worst <= 1e-6);
  }
}

TEST_CASE("a sharp foreground does not bleed onto a blurred background and a blurred foreground spreads") {
  // A red square over a green background. Case 1: square at the focus (sharp), background far (blurred).
  io::ImageF color = io::ImageF::filled(W, H, 4, 0.0f), z = io::ImageF::filled(W, H, 1, 3000.0f);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const bool square = x >= 32 && x < 64 && y >= 16 && y < 48;
      color.at(x, y, square ? 0 : 1) = 1.0f;
      color.at(x, y, 3) = 1.0f;
      if (square) z.at(x, y, 0) = 600.0f;
    }
  const io::ImageF sharp_front = run("focus_mm: 600, pupil_mm: 4", color, z);
  double red_outside = 0, green_inside = 0;
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const bool square = x >= 32 && x < 64 && y >= 16 && y < 48;
      if (!square) red_outside = std::max(red_outside, double(sharp_front.at(x, y, 0)));
      else green_inside = std::max(green_inside, double(sharp_front.at(x, y, 1)));
    }
  INFO("sharp front: max red outside the square " << red_outside << ", max green inside " << green_inside);
  CHECK(red_outside == 0.0);   // no bleeding of the sharp foreground onto the blurred background
  CHECK(green_inside == 0.0);  // and the blurred background does not leak into the sharp square
  // Case 2: square near and out of focus, background at the focus (sharp): the square spreads over it.
  for (uint32_t i = 0; i < W * H; ++i) z.data[i] = z.data[i] == 600.0f ? 300.0f : 600.0f;
  const double c = coc_px(4, 600, 300);
  REQUIRE(c > 3);
  const io::ImageF blurred_front = run("focus_mm: 600, pupil_mm: 4", color, z);
  CHECK(blurred_front.at(30, 32, 0) > 0.05);   // 2 px left of the square: covered by its blur
  CHECK(blurred_front.at(5, 5, 1) == 1.0f);    // far from it: the sharp background untouched
  CHECK(blurred_front.at(5, 5, 0) == 0.0f);
}

TEST_CASE("dof gives finite output at the extremes of depth and focus") {
  const io::ImageF color = test::random_image(W, H, 4, 47);
  io::ImageF z = io::ImageF::filled(W, H, 1, 500.0f);
  const float inf = std::numeric_limits<float>::infinity();
  for (uint32_t x = 0; x < W; ++x) {
    z.at(x, 0, 0) = 0.0f;
    z.at(x, 1, 0) = inf;
    z.at(x, 2, 0) = std::nanf("");
    z.at(x, 3, 0) = -5.0f;
    z.at(x, 4, 0) = 1e-3f;
  }
  for (const std::string params : {"focus_mm: 600", "focus_mm: 1000000000000", "pupil_mm: 20, focus_mm: 1"}) {
    const io::ImageF out = run(params, color, z);
    size_t bad = 0;
    for (float v : out.data) bad += !std::isfinite(v);
    INFO(params << ": " << bad << " non-finite values");
    CHECK(bad == 0);
  }
}

TEST_CASE("dof reads a reversed-Z d32 depth buffer from the raster pass with every mapping") {
  for (const std::string mapping : {"reversed", "standard", "reversed_infinite"}) {
    const std::string g = "vrgraph: 1\ndisplay: monitor_27in_1080p_800mm\nscene: {preset: ee267, tessellation: 4, backdrop: true}\n"
                          "passes:\n  - {name: r, type: raster, out: {color: c, depth: z}, params: {size: [160, 90], depth: " +
                          mapping + "}}\n  - {name: d, type: dof, in: {color: c, depth: z}, out: {dst: out}, "
                          "params: {depth_mapping: " + mapping + ", pupil_mm: 8}}\noutputs: [out, c]\n";
    const auto out = test::run_graph(g);
    size_t bad = 0, changed = 0;
    for (size_t i = 0; i < out.at("out").data.size(); ++i) {
      bad += !std::isfinite(out.at("out").data[i]);
      changed += out.at("out").data[i] != out.at("c").data[i];
    }
    INFO(mapping << ": " << changed << " values changed by the blur");
    CHECK(bad == 0);
    CHECK(changed > 100);  // the backdrop at 1100 mm is out of focus when focused on the front teapot
  }
}

TEST_CASE("dof at half resolution stays sharp in focus and approximates the full-resolution blur") {
  const io::ImageF color = test::random_image(W, H, 4, 53);
  io::ImageF z = io::ImageF::filled(W, H, 1, 600.0f);
  CHECK(run("focus_mm: 600, pupil_mm: 4, half_res: true", color, z).data == color.data);  // in focus: the input
  // Left half in focus, right half a far plane blurred by about 7 px: half resolution against full.
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = W / 2; x < W; ++x) z.at(x, y, 0) = 3000.0f;
  const io::ImageF full = run("focus_mm: 600, pupil_mm: 4", color, z);
  const io::ImageF half = run("focus_mm: 600, pupil_mm: 4, half_res: true", color, z);
  double sum = 0, in_focus_max = 0;
  size_t n = 0;
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c) {
        const double e = std::fabs(full.at(x, y, c) - half.at(x, y, c));
        if (x < W / 2 - 12) in_focus_max = std::max(in_focus_max, e);  // away from the blurred half's reach
        if (x >= W / 2 + 12) {
          sum += e;
          ++n;
        }
      }
  INFO("half against full: in focus max " << in_focus_max << ", blurred mean abs " << sum / double(n));
  // Half resolution copies in-focus pixels exactly; the full-resolution gather normalises (c·w)/w for an in-focus
  // pixel next to a blurred tile, which can round one rgba16f step away.
  CHECK(in_focus_max <= 1.0 / 2048);
  CHECK(sum / double(n) < 0.02);  // white noise blurred over ~150 pixels: both are near 0.5 with small residuals
}

TEST_CASE("dof focus smoothing starts at the gaze depth and holds it for a still image") {
  const io::ImageF color = test::random_image(W, H, 4, 59);
  io::ImageF z = io::ImageF::filled(W, H, 1, 2000.0f);
  for (uint32_t y = 20; y < 44; ++y)
    for (uint32_t x = 36; x < 60; ++x) z.at(x, y, 0) = 700.0f;  // the gaze (image centre) looks at this square
  const std::string g = dof_graph("pupil_mm: 6, gaze: [48, 32]");
  const std::string smoothed = dof_graph("pupil_mm: 6, gaze: [48, 32], focus_smoothing: 0.9");
  const auto once = test::run_graph(g, {{"color", color}, {"z", z}}, 1).at("out");
  // The history image is undefined before frame 0: frame 0 must take the target, and later frames keep it.
  for (int frames : {1, 4}) {
    const auto out = test::run_graph(smoothed, {{"color", color}, {"z", z}}, frames).at("out");
    INFO(frames << " frames");
    CHECK(out.data == once.data);
  }
  // Focused on the square: its centre is sharp (the input), the far background around it is not.
  CHECK(once.at(48, 32, 0) == color.at(48, 32, 0));
  CHECK(once.at(5, 5, 0) != color.at(5, 5, 0));
}

TEST_CASE("dof with euclidean distance keeps a sphere around the eye in focus and axial depth does not") {
  // Axial depth z = D / sqrt(1 + x² + y²) (x, y: the pixel's tan-angles through the profile's frustum) puts every
  // pixel at Euclidean distance D, so focusing at D leaves the image exactly as it was. Read as axial depth, the
  // same image is nearer off the axis: with a 12 mm pupil, 2.5 px of blur at the corners.
  Diagnostics d;
  auto p = optics::load_profile("guenter_1080p_590mm", graph::default_config_dirs(), d);
  REQUIRE(p);
  const optics::Frustum f = optics::eye_frustum(*p, optics::Eye::mono, 1.0);
  const double D = 600;
  const io::ImageF color = test::random_image(W, H, 4, 61);
  io::ImageF z = io::ImageF::filled(W, H, 1, 0.0f);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const double tx = (f.left + (f.right - f.left) * (x + 0.5) / W) / f.near;
      const double ty = (f.top + (f.bottom - f.top) * (y + 0.5) / H) / f.near;
      z.at(x, y, 0) = float(D / std::sqrt(1 + tx * tx + ty * ty));
    }
  const double corner_coc = coc_px(12, D, z.at(0, 0, 0));
  INFO("axial reading: circle of confusion " << corner_coc << " px at the corner");
  REQUIRE(corner_coc > 1.0);
  CHECK(run("focus_mm: 600, pupil_mm: 12, distance: euclidean", color, z).data == color.data);
  CHECK(run("focus_mm: 600, pupil_mm: 12, distance: axial", color, z).data != color.data);
}

TEST_CASE("dof gathers every tile of an image with more tiles than one dispatch row holds") {
  // 2900x2900 has 182 x 182 = 33124 tiles: more than the 32768 groups of one dispatch row (shaders/dof_tiles.glsl),
  // so the gather's indirect dispatch has two rows. A blurred plane must change every tile of a noise image.
  constexpr uint32_t S = 2900, T = 16, tiles = (S + T - 1) / T;
  REQUIRE(tiles * tiles > 32768);
  const io::ImageF color = test::random_image(S, S, 4, 67);
  const io::ImageF z = io::ImageF::filled(S, S, 1, 1200.0f);
  const io::ImageF out = test::run_graph(dof_graph("focus_mm: 600, pupil_mm: 4, samples: spiral, taps: 4"),
                                         {{"color", color}, {"z", z}}).at("out");
  std::vector<int> changed(size_t(tiles) * tiles, 0);
  for (uint32_t y = 0; y < S; ++y)
    for (uint32_t x = 0; x < S; ++x)
      if (out.at(x, y, 0) != color.at(x, y, 0)) changed[size_t(y / T) * tiles + x / T] = 1;
  size_t untouched = 0;
  for (int c : changed) untouched += c == 0;
  INFO(untouched << " of " << changed.size() << " tiles left sharp");
  CHECK(untouched == 0);
}

TEST_CASE("a spiral whose taps cost as much as the tile's disc takes the disc, and a shorter one takes its own taps") {
  // A plane at one distance: every tile's reach is its circle of confusion c, and the disc holds the offsets o != 0
  // with |o| <= c + 0.5. A spiral tap costs 1.5 disc taps (docs/dof.md), so a spiral of T taps takes the disc itself
  // while the disc has at most floor(1.5·T) taps; one tap fewer than the least such T and it takes the spiral,
  // checked against a CPU spiral.
  const double focus = 600, plane = 1200;
  const float c = float(coc_px(4, focus, plane));
  REQUIRE(c > 3.5);
  int disc_taps = 0;
  for (int y = -8; y <= 8; ++y)
    for (int x = -8; x <= 8; ++x) disc_taps += (x != 0 || y != 0) && std::sqrt(float(x * x + y * y)) <= c + 0.5f;
  INFO("circle of confusion " << c << " px, " << disc_taps << " disc taps");
  REQUIRE(disc_taps > 40);
  const io::ImageF color = test::random_image(W, H, 4, 71);
  const io::ImageF z = io::ImageF::filled(W, H, 1, float(plane));
  const std::string base = "focus_mm: 600, pupil_mm: 4, output_format: rgba32f, ";
  const io::ImageF disc = run(base + "samples: disc", color, z);
  int least = 1;  // the fewest spiral taps that cost as much as the disc
  while (int(1.5 * least) < disc_taps) ++least;
  INFO("a spiral of " << least << " taps or more takes the disc");
  CHECK(run(base + "samples: spiral, taps: " + std::to_string(least), color, z).data == disc.data);
  CHECK(run(base + "samples: spiral, taps: 200", color, z).data == disc.data);

  const int n = least - 1;
  const io::ImageF spiral = run(base + "samples: spiral, taps: " + std::to_string(n), color, z);
  CHECK(spiral.data != disc.data);
  // The CPU spiral: tap i at angle 2.39996·i and radius sqrt((i + 0.5)/n)·c, rounded to a pixel; every tap has the
  // plane's disc, so the weights 1/(π·c²) cancel and each tap counts with its coverage clamp(c − |o| + 0.5, 0, 1).
  double worst = 0;
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x)
      for (int ch = 0; ch < 4; ++ch) {
        double sum = color.at(x, y, ch), total = 1;
        for (int i = 0; i < n; ++i) {
          const double a = 2.399963229728653 * i, r = std::sqrt((i + 0.5) / n);
          const int ox = int(std::lround(float(r * std::cos(a)) * c)), oy = int(std::lround(float(r * std::sin(a)) * c));
          const int qx = int(x) + ox, qy = int(y) + oy;
          if ((ox == 0 && oy == 0) || qx < 0 || qy < 0 || qx >= int(W) || qy >= int(H)) continue;
          const double d = std::sqrt(double(ox * ox + oy * oy));
          if (d > c + 0.5) continue;
          const double cov = std::clamp(c - d + 0.5, 0.0, 1.0);
          sum += cov * color.at(uint32_t(qx), uint32_t(qy), ch);
          total += cov;
        }
        worst = std::max(worst, std::fabs(spiral.at(x, y, ch) - sum / total));
      }
  INFO("spiral of " << n << " taps: max abs error against the CPU spiral " << worst);
  CHECK(worst <= 1e-6);
}
