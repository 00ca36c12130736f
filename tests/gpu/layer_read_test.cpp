// The distortion reading foveated_raster's layers directly (docs/foveation.md, "Reading the layers") against the
// same graph with the layers composited first, and both against the full-resolution render distorted: where every
// sample of a panel pixel lies inside the fovea beyond its blend band, reading the layers must give the composite's
// result within one rgba16f step; elsewhere its error against the full render must stay that of the composite.
// Which panel pixels sample the fovea comes from engine/optics (the warp, the render target, the planner), not from
// the shader.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "optics/stereo.hpp"
#include "passes/builtin.hpp"
#include "passes/foveated_raster/layer_tiles.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "../support/reference.hpp"

using namespace vrg;

namespace {

const std::vector<std::string> kPanel{"display.resolution=[432,240]"};

std::string headset_graph(const std::string& eye_pass, const std::string& panel_params) {
  return "vrgraph: 1\ndisplay: rift_cv1\nscene: {preset: ee267, tessellation: 8, backdrop: true}\npasses:\n"
         "  - {name: left, type: " + eye_pass + ", out: {" + (eye_pass == "raster" ? "color" : "dst") +
         ": left_eye}, params: {eye: left, target: distortion" + (eye_pass == "raster" ? "" : ", m: 0.05, blend_px: 6, s2: 2, s3: 4") +
         "}}\n  - {name: right, type: raster, out: {color: right_eye}, params: {eye: right, target: distortion}}\n"
         "  - {name: panel, type: distort, in: {left: left_eye, right: right_eye}, out: {dst: panel}, params: "
         "{target: distortion" + panel_params + "}}\noutputs: [panel]\n";
}

// For each pixel of the left eye's viewport: whether all three channels sample the fovea's square at least
// `inset` pixels inside it (docs/distortion.md: the warp around the lens centre, then the render target's field).
std::vector<bool> samples_fovea(const std::vector<std::string>& sets, double inset) {
  Diagnostics d;
  auto plan = graph::compile_graph_text(headset_graph("foveated_raster", ""), "<g>", sets, passes::builtin_registry(), d);
  REQUIRE(plan);
  const optics::DisplayProfile& p = *plan->display_profile;
  const graph::PlannedPass& fp = plan->passes.at(size_t(plan->find_pass("left")));
  const Extent image = plan->resources[size_t(fp.outputs.at("dst"))].size;
  const optics::LayerPlan fovea = passes::foveated_layers(fp.params, p, image).layers.front();
  const optics::LensWarp w = optics::lens_warp(p);
  const Extent viewport = optics::eye_resolution(p);
  const double px_to_r = p.width_mm / (2.0 * viewport.width) / w.radius_scale_mm;
  const glm::dvec2 lc = optics::lens_center_uv(p, optics::Eye::left);
  const glm::dvec2 centre{lc.x * viewport.width, lc.y * viewport.height};
  const optics::DistortionTarget t = optics::distortion_target(p, w, optics::Eye::left);
  std::vector<bool> out(viewport.pixels());
  for (uint32_t y = 0; y < viewport.height; ++y)
    for (uint32_t x = 0; x < viewport.width; ++x) {
      bool inside = true;
      for (int c = 0; c < 3; ++c) {
        const glm::dvec2 s = optics::warped_sample_px(w, centre, px_to_r, {x + 0.5, y + 0.5}, c);
        const double u = (s.x - t.x0) * t.size.width / (t.x1 - t.x0), v = (s.y - t.y0) * t.size.height / (t.y1 - t.y0);
        inside &= u >= fovea.x0 + inset && u < fovea.x1 - inset && v >= fovea.y0 + inset && v < fovea.y1 - inset;
      }
      out[size_t(y) * viewport.width + x] = inside;
    }
  return out;
}

struct Errors {
  size_t fovea_pixels = 0;
  double fovea_worst_ulps = 0;          // reading the layers against the composite, inside the fovea
  double direct_mean = 0, composite_mean = 0;  // against the full render, elsewhere
  double direct_max = 0, composite_max = 0;
};

// The full-resolution render distorted by `method`: the same whatever the gaze, so rendered once per method.
const io::ImageF& full_render(const std::string& method) {
  static std::map<std::string, io::ImageF> done;
  if (!done.count(method))
    done[method] = test::run_graph(headset_graph("raster", ", method: " + method), {}, 1, kPanel).at("panel");
  return done.at(method);
}

Errors compare(const std::string& method, const std::string& gaze_set) {
  std::vector<std::string> sets = kPanel;
  if (!gaze_set.empty()) sets.push_back(gaze_set);
  const std::string m = ", method: " + method;
  const io::ImageF direct = test::run_graph(headset_graph("foveated_raster", m), {}, 1, sets).at("panel");
  const io::ImageF composite =
      test::run_graph(headset_graph("foveated_raster", m + ", read_layers: false"), {}, 1, sets).at("panel");
  const io::ImageF& full = full_render(method);
  // Beyond the blend band and the bilinear footprint (and the LUT's interpolation of the sample positions).
  const std::vector<bool> fovea = samples_fovea(sets, 6 + 2 + (method == "lut" ? 4 : 0));
  Errors e;
  const uint32_t vw = direct.width / 2;  // the left eye's half of the panel
  size_t elsewhere = 0;
  for (uint32_t y = 0; y < direct.height; ++y)
    for (uint32_t x = 0; x < vw; ++x)
      for (int c = 0; c < 3; ++c) {
        const double a = direct.at(x, y, c), b = composite.at(x, y, c), f = full.at(x, y, c);
        if (fovea[size_t(y) * vw + x]) {
          e.fovea_pixels += c == 0;
          e.fovea_worst_ulps = std::max(e.fovea_worst_ulps, std::fabs(a - b) / test::half_ulp(b));
        } else {
          ++elsewhere;
          e.direct_mean += std::fabs(a - f), e.composite_mean += std::fabs(b - f);
          e.direct_max = std::max(e.direct_max, std::fabs(a - f)), e.composite_max = std::max(e.composite_max, std::fabs(b - f));
        }
      }
  e.direct_mean /= double(elsewhere), e.composite_mean /= double(elsewhere);
  return e;
}

// Whether (x, y) lies near an edge of an inner layer's square: at most `outside` pixels outside it and less than
// `inside` inside it (edges on the image border included, which only leaves out a few more pixels).
bool near_square_edge(const optics::FoveationPlan& plan, int x, int y, int outside, int inside) {
  for (size_t i = 0; i + 1 < plan.layers.size(); ++i) {
    const optics::LayerPlan& l = plan.layers[i];
    const bool near = x >= l.x0 - outside && x < l.x1 + outside && y >= l.y0 - outside && y < l.y1 + outside;
    const bool core = x >= l.x0 + inside && x < l.x1 - inside && y >= l.y0 + inside && y < l.y1 - inside;
    if (near && !core) return true;
  }
  return false;
}

// Reading the layers (`a`) against compositing first (`b`), color channels: the values not excluded, how many of
// them differ, and the largest difference over the whole image in rgba16f steps.
struct Agreement {
  size_t compared = 0, differ = 0;
  double worst_steps = 0;
};
Agreement agreement(const io::ImageF& a, const io::ImageF& b, const std::function<bool(int x, int y)>& excluded) {
  Agreement g;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double u = a.at(x, y, c), v = b.at(x, y, c);
        g.worst_steps = std::max(g.worst_steps, std::fabs(u - v) / test::half_ulp(v));
        if (excluded(int(x), int(y))) continue;
        ++g.compared;
        g.differ += u != v;
      }
  return g;
}

}  // namespace

TEST_CASE("distort reading the layers matches composite-then-distort") {
  const std::string method = GENERATE(std::string("analytic"), std::string("lut"), std::string("mesh"));
  // The gaze at the centre, and near a corner of the image, where the squares clip at its border.
  const std::string gaze = GENERATE(std::string(""), std::string("left.gaze=[70,90]"));
  const Errors e = compare(method, gaze);
  INFO(method << " " << gaze << ": " << e.fovea_pixels << " panel pixels sample the fovea, worst "
              << e.fovea_worst_ulps << " rgba16f steps from the composite's; elsewhere against the full render: mean "
              << e.direct_mean << " (composite " << e.composite_mean << "), max " << e.direct_max << " (composite "
              << e.composite_max << ")");
  CHECK(e.fovea_pixels > 500);
  CHECK(e.fovea_worst_ulps <= 1.0);
  CHECK(e.direct_mean > 0);  // the periphery is coarser than the full render
  CHECK(e.direct_mean <= 1.05 * e.composite_mean);
  CHECK(e.direct_max <= 1.05 * e.composite_max);
}

TEST_CASE("an eye image every reader takes as layers is not composited and has no memory") {
  Diagnostics d;
  auto plan = graph::compile_graph_text(headset_graph("foveated_raster", ""), "<g>", kPanel, passes::builtin_registry(), d);
  REQUIRE(plan);
  const graph::PlannedResource& eye = plan->resources[size_t(plan->find_resource("left_eye"))];
  const int n = int(eye.layers.size());
  REQUIRE(n >= 2);
  CHECK(eye.first_step < 0);
  CHECK(eye.block < 0);
  for (int i = 0; i < n; ++i) CHECK(plan->resources[size_t(eye.layers[size_t(i)])].name == "left.layer" + std::to_string(i));
  const graph::PlannedPass& left = plan->passes.at(size_t(plan->find_pass("left")));
  CHECK(left.step_count == n);  // the draws; no composite
  bool noted = false;
  for (const std::string& n : plan->notes) noted |= n.find("'left_eye' is not composited") != std::string::npos;
  CHECK(noted);
  // The panel's step for the left eye reads each layer.
  const graph::PlannedPass& panel = plan->passes.at(size_t(plan->find_pass("panel")));
  size_t layer_reads = 0;
  for (const graph::StepResourceUse& u : plan->steps[size_t(panel.first_step)].uses)
    for (int l : eye.layers) layer_reads += u.resource == l;
  CHECK(layer_reads == size_t(n));
  // Listed as an output, or read by a second pass that needs the image itself, it is composited as before.
  const std::string listed = std::string("outputs: [panel, left_eye]\n");
  const std::string copied = std::string("  - {name: keep, type: copy, in: {src: left_eye}, out: {dst: kept}}\n") +
                             "outputs: [panel, kept]\n";
  for (const std::string& extra : {listed, copied}) {
    std::string g = headset_graph("foveated_raster", "");
    g.replace(g.find("outputs: [panel]\n"), std::string("outputs: [panel]\n").size(), extra);
    auto p2 = graph::compile_graph_text(g, "<g>", kPanel, passes::builtin_registry(), d);
    REQUIRE(p2);
    CHECK_FALSE(p2->resources[size_t(p2->find_resource("left_eye"))].layered());
    // n draws, n composites and the copy of the fovea's interior (passes::composite_copy_step).
    CHECK(p2->passes.at(size_t(p2->find_pass("left"))).step_count == 2 * n + 1);
  }
}

TEST_CASE("a distortion tile reads one layer only where every sample has that layer's weight 1") {
  // Two layers on a 400x400 image: the fovea's square, then the outermost over everything; a 10 px blend band
  // inside each edge of the square that is not the image's border.
  passes::LayerSetPush s{};
  auto square = [&](int x0, int y0, int x1, int y1) {
    s.rect[0][0] = x0, s.rect[0][1] = y0, s.rect[0][2] = x1, s.rect[0][3] = y1;
    s.rect[1][2] = s.rect[1][3] = 400;
  };
  const Extent image{400, 400};
  auto layer = [&](double x0, double y0, double x1, double y1) {
    return passes::tile_layer({x0, y0, x1, y1}, s, 2, 10.0, image);
  };
  square(100, 100, 200, 200);
  CHECK(layer(120, 120, 130, 130) == 0);   // inside, beyond the band
  CHECK(layer(110, 110, 189.9, 189.9) == 0);
  CHECK(layer(105, 120, 130, 130) == -1);  // in the band: the samples blend
  CHECK(layer(120, 120, 190, 130) == -1);  // the band at the far edge (weight below 1 past x = 190)
  CHECK(layer(190, 150, 215, 160) == -1);  // across the edge
  CHECK(layer(300, 300, 310, 310) == 1);   // the outermost alone
  CHECK(layer(200, 120, 210, 130) == 1);   // just outside: the square ends before x = 200
  CHECK(layer(90, 120, 99.9, 130) == 1);
  CHECK(layer(90, 120, 100, 130) == -1);   // touches its first column
  CHECK(layer(-30, -30, -10, -10) == 1);   // outside the image: black whatever is there
  // A square at the image's corner: its edges on the border are no boundaries, so no band there.
  square(0, 0, 100, 100);
  CHECK(layer(0, 0, 5, 5) == 0);
  CHECK(layer(-8, -8, 5, 5) == 0);  // clipped to the image first
  CHECK(layer(0, 0, 95, 5) == -1);  // the band inside x = 100
}

TEST_CASE("a tile in a band reads two layers only where nothing finer touches it and the coarser one weighs 1") {
  // Three layers on a 400x400 image: the fovea's square inside the middle layer's, a 10 px band inside each.
  passes::LayerSetPush s{};
  const int squares[2][4] = {{150, 150, 250, 250}, {100, 100, 300, 300}};
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 4; ++c) s.rect[i][c] = squares[i][c];
  s.rect[2][2] = s.rect[2][3] = 400;
  const Extent image{400, 400};
  auto pair = [&](double x0, double y0, double x1, double y1) {
    return passes::tile_pair({x0, y0, x1, y1}, s, 3, 10.0, image);
  };
  CHECK(pair(152, 170, 158, 180) == 0);   // the fovea's band, inside the middle layer's core: fovea over middle
  CHECK(pair(102, 170, 108, 180) == 1);   // the middle layer's band, nothing finer near: middle over the outermost
  CHECK(pair(105, 145, 112, 155) == 1);   // the middle layer's band, clear of the fovea (which starts at x = 150)
  CHECK(pair(160, 170, 170, 180) == -1);  // the fovea's core: one layer, not a pair
  CHECK(pair(350, 350, 360, 360) == -1);  // the outermost alone
  CHECK(pair(95, 170, 105, 180) == 1);    // across the middle layer's edge: only it and the outermost
  // The fovea's band where the middle layer does not weigh 1 under it: the whole set blends.
  s.rect[0][0] = 102;
  CHECK(pair(103, 170, 108, 180) == -1);
  // Whatever a tile is sorted into, every sample weighs the layers as that list's kernel assumes (brute force).
  for (double y = 80; y < 320; y += 7)
    for (double x = 80; x < 320; x += 7) {
      const int k = pair(x, y, x + 6, y + 6);
      if (k < 0) continue;
      for (double py = y; py <= y + 6; py += 1)
        for (double px = x; px <= x + 6; px += 1) {
          auto weight = [&](int i) {  // shaders/foveated_layers.glsl, layer_weight
            const int* r = s.rect[i];
            if (px < r[0] || py < r[1] || px >= r[2] || py >= r[3]) return 0.0;
            const double d = std::min({px - r[0], py - r[1], r[2] - px, r[3] - py});
            return d < 10.0 ? std::clamp(d / 10.0, 0.0, 1.0) : 1.0;
          };
          INFO("tile at " << x << ", " << y << " sorted as layer " << k << " over " << k + 1 << "; sample " << px
                          << ", " << py);
          for (int i = 0; i < k; ++i) CHECK(weight(i) == 0.0);
          if (k + 1 < 2) CHECK(weight(k + 1) == 1.0);
        }
    }
}

TEST_CASE("the display step (convert) reading the layers matches composite-then-convert") {
  // A desktop panel has no lens: its display step, `convert`, samples the layer set at its own pixel centres,
  // where the composite evaluates each layer at the same positions with the same arithmetic (vertical, then
  // horizontal). Outside the blend bands every pixel is the composite's bit for bit; in a band the composite rounds
  // to rgba16f after each layer it blends and the reader once, so they differ by at most one rgba16f step per
  // blended layer (two here). The gazes clip the squares at the border and off it, which changes how many parts
  // each composite dispatch covers (shaders/area_groups.glsl) and how much of the fovea is copied.
  for (const std::string gaze : {"", ", gaze: [120, 100]", ", gaze: [760, 10]", ", gaze: [-30, 400]"}) {
    auto graph = [&](bool layers) {
      return "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: ee267, tessellation: 8, backdrop: true}\n"
             "resources: {shown: {format: rgba16f}}\npasses:\n"
             "  - {name: fov, type: foveated_raster, out: {dst: eye}, params: {m: 0.05, s2: 2, s3: 4, blend_px: 8" +
             gaze + "}}\n  - {name: show, type: convert, in: {src: eye}, out: {dst: shown}, params: {read_layers: " +
             (layers ? "true" : "false") + "}}\noutputs: [shown]\n";
    };
    const std::vector<std::string> small{"display.resolution=[768,432]"};
    Diagnostics d;
    const auto plan = graph::compile_graph_text(graph(true), "<g>", small, passes::builtin_registry(), d);
    REQUIRE(plan);
    const graph::PlannedResource& eye = plan->resources[size_t(plan->find_resource("eye"))];
    REQUIRE(eye.layers.size() == 3);
    CHECK(eye.block < 0);  // never made
    const graph::PlannedPass& fp = plan->passes.at(size_t(plan->find_pass("fov")));
    const optics::FoveationPlan layers = passes::foveated_layers(fp.params, *plan->display_profile, eye.size);
    const io::ImageF direct = test::run_graph(graph(true), {}, 1, small).at("shown");
    const io::ImageF composite = test::run_graph(graph(false), {}, 1, small).at("shown");
    // Away from each inner square's blend band (one pixel wider).
    const Agreement g = agreement(direct, composite, [&](int x, int y) { return near_square_edge(layers, x, y, 0, 8 + 1); });
    INFO("gaze" << gaze << ": " << g.differ << " of " << g.compared << " values outside the blend bands differ, "
                << "worst " << g.worst_steps << " rgba16f steps over the image");
    CHECK(g.compared > direct.data.size() / 2);
    CHECK(g.differ == 0);
    CHECK(g.worst_steps <= 2.0);
  }
}

TEST_CASE("the display step reads a view depth layer set (r32f) without NaN where the background is infinite") {
  // foveated_raster's view depth layers are r32f, and with reversed_infinite its background is +inf: where a finer
  // layer covers a coarser one at full weight the reader takes the finer alone, so an infinite texel under it
  // cannot turn into NaN. Compared with converting the composited view depth: identical in the fovea, and the
  // same infinities everywhere.
  auto graph = [](bool layers) {
    return std::string("vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: ee267, tessellation: 8}\n"
                       "resources: {shown: {format: rgba16f}}\npasses:\n"
                       "  - {name: fov, type: foveated_raster, out: {dst: eye, view_depth: z}, params: {m: 0.05, s2: 2, "
                       "s3: 4, blend_px: 8, depth: reversed_infinite}}\n"
                       "  - {name: show, type: convert, in: {src: z}, out: {dst: shown}, params: {read_layers: ") +
           (layers ? "true" : "false") + "}}\noutputs: [eye, shown]\n";
  };
  const std::vector<std::string> small{"display.resolution=[768,432]"};
  const io::ImageF direct = test::run_graph(graph(true), {}, 1, small).at("shown");
  const io::ImageF composite = test::run_graph(graph(false), {}, 1, small).at("shown");
  size_t nan = 0, inf_mismatch = 0, infinite = 0;
  double worst = 0;
  for (size_t i = 0; i < direct.data.size(); ++i) {
    const double a = direct.data[i], b = composite.data[i];
    nan += std::isnan(a);
    infinite += std::isinf(b);
    if (std::isinf(a) || std::isinf(b)) {
      inf_mismatch += a != b;
      continue;
    }
    worst = std::max(worst, std::fabs(a - b) / test::half_ulp(b));
  }
  INFO(nan << " NaN, " << infinite << " infinite values (" << inf_mismatch << " not matched), worst finite difference "
           << worst << " rgba16f steps");
  CHECK(nan == 0);
  CHECK(infinite > 1000);  // the background is there
  CHECK(inf_mismatch == 0);
  CHECK(worst <= 2.0);
}

namespace {

// A foveated eye with its view depth, and depth of field on it: `dof_params` added to the dof pass's.
std::string dof_layers_graph(const std::string& fov_params, const std::string& dof_params, int pupil_mm = 8,
                             int blend_px = 6) {
  return "vrgraph: 1\ndisplay: rift_cv1\nscene: {preset: ee267, tessellation: 8, backdrop: true}\npasses:\n"
         "  - {name: fov, type: foveated_raster, out: {dst: sharp, view_depth: z}, params: {eye: left, target: "
         "distortion, m: 0.05, s2: 2, s3: 4, blend_px: " + std::to_string(blend_px) + fov_params + "}}\n"
         "  - {name: blur, type: dof, in: {color: sharp, depth: z}, out: {dst: eye}, params: {eye: left, target: "
         "distortion, pupil_mm: " + std::to_string(pupil_mm) + dof_params + "}}\noutputs: [eye]\n";
}

}  // namespace

TEST_CASE("dof reading the layers matches composite-then-dof") {
  // dof's steps read the layer sets at pixel centres where the composite writes its pixels, with the same
  // arithmetic: the sharp color and the view depth are the composite's bit for bit outside the blend bands. A
  // blurred pixel takes in neighbours up to max_radius_px away, and the tile classification reaches two 16-pixel
  // tiles, so outside the bands widened by that the result must be the same bit for bit; in and near a band the
  // composite rounds after each layer it blends and the reader once, so they may differ by a step or two.
  const std::string samples = GENERATE(std::string("disc"), std::string("spiral"));
  const std::string gaze = GENERATE(std::string(""), std::string(", gaze: [90, 110]"));
  const std::string dof = ", samples: " + samples + ", distance: euclidean, focus_mm: 150";
  const std::vector<std::string> small{"display.resolution=[432,240]"};
  Diagnostics d;
  const auto plan = graph::compile_graph_text(dof_layers_graph(gaze, dof), "<g>", small, passes::builtin_registry(), d);
  REQUIRE(plan);
  const graph::PlannedPass& fp = plan->passes.at(size_t(plan->find_pass("fov")));
  const Extent size = plan->resources[size_t(fp.outputs.at("dst"))].size;
  const optics::FoveationPlan layers = passes::foveated_layers(fp.params, *plan->display_profile, size);
  REQUIRE(layers.layers.size() >= 2);
  for (const char* name : {"sharp", "z"}) {
    const graph::PlannedResource& r = plan->resources[size_t(plan->find_resource(name))];
    CHECK(r.layers.size() == layers.layers.size());
    CHECK(r.block < 0);  // never made
  }
  const int reach = 6 + 11 + 2 * 16 + 1;  // the band, the largest radius, two tiles, the bilinear footprint
  const io::ImageF direct = test::run_graph(dof_layers_graph(gaze, dof), {}, 1, small).at("eye");
  const io::ImageF composite = test::run_graph(dof_layers_graph(gaze, dof + ", read_layers: false"), {}, 1, small).at("eye");
  const io::ImageF sharp = test::run_graph(dof_layers_graph(gaze, dof, 0), {}, 1, small).at("eye");
  const Agreement g = agreement(direct, composite, [&](int x, int y) { return near_square_edge(layers, x, y, reach, reach); });
  size_t blurred = 0;
  for (size_t i = 0; i < composite.data.size(); ++i) blurred += i % 4 != 3 && composite.data[i] != sharp.data[i];
  INFO(samples << gaze << ": " << g.differ << " of " << g.compared << " values away from the blend bands differ, "
               << "worst " << g.worst_steps << " rgba16f steps over the image; " << blurred << " values blurred");
  CHECK(g.compared > direct.data.size() / 8);
  CHECK(blurred > direct.data.size() / 20);  // the depth of field is at work
  CHECK(g.differ == 0);
  CHECK(g.worst_steps <= 2.0);
}

TEST_CASE("dof at half resolution or into rgba32f reads composited images, and read_layers: false keeps them") {
  const std::vector<std::string> small{"display.resolution=[432,240]"};
  for (const std::string params : {", half_res: true", ", output_format: rgba32f", ", read_layers: false"}) {
    Diagnostics d;
    const auto plan = graph::compile_graph_text(dof_layers_graph("", params), "<g>", small, passes::builtin_registry(), d);
    REQUIRE(plan);
    for (const char* name : {"sharp", "z"}) {
      INFO(params << ": " << name);
      const graph::PlannedResource& r = plan->resources[size_t(plan->find_resource(name))];
      CHECK(r.layers.empty());
      CHECK(r.block >= 0);
    }
  }
}

TEST_CASE("every layer reader gives the same values with its tiles sorted as with every tile blending the set") {
  // Sorting a reader's tiles (one layer alone, a layer over the next coarser one, or the whole set) only leaves out
  // layers whose weight is 0 or that lie under a layer of weight 1, so `layer_tiles: sorted` must give exactly what
  // `layer_tiles: blended` gives, at every pixel, bands included: for the display step, the distortion's compute
  // methods and the depth of field, with three and four layers, at gazes that clip the squares at the border.
  const std::vector<std::string> panel{"display.resolution=[864,480]"};
  auto same = [](const io::ImageF& a, const io::ImageF& b) {
    size_t differ = 0;
    for (size_t i = 0; i < a.data.size(); ++i) differ += a.data[i] != b.data[i];
    return differ;
  };
  // Blend bands of 6 px, and of 130 px, where a finer layer's band reaches into a coarser one's (the case the pairs
  // must leave to the whole set's blend).
  const std::vector<std::pair<int, std::string>> cases{{6, ""}, {6, ", gaze: [60, 400]"}, {130, ""}};
  for (const std::string layers : {"3", "4"})
    for (const auto& [band, gaze] : cases) {
      const std::string fov = ", layers: " + layers + ", m: 0.05, blend_px: " + std::to_string(band) + gaze;
      auto desktop = [&](const std::string& tiles) {
        return "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: ee267, tessellation: 8, backdrop: true}\n"
               "resources: {shown: {format: rgba16f}}\npasses:\n"
               "  - {name: fov, type: foveated_raster, out: {dst: eye}, params: {" + fov.substr(2) + "}}\n"
               "  - {name: show, type: convert, in: {src: eye}, out: {dst: shown}, params: {layer_tiles: " + tiles +
               "}}\noutputs: [shown]\n";
      };
      Diagnostics d;
      const auto plan = graph::compile_graph_text(desktop("sorted"), "<g>", panel, passes::builtin_registry(), d);
      REQUIRE(plan);
      const size_t n = plan->resources[size_t(plan->find_resource("eye"))].layers.size();
      INFO(layers << " layers asked, " << n << " planned, blend_px " << band << gaze);
      CHECK(n == size_t(std::stoi(layers)));
      CHECK(same(test::run_graph(desktop("sorted"), {}, 1, panel).at("shown"),
                 test::run_graph(desktop("blended"), {}, 1, panel).at("shown")) == 0);
      for (const std::string method : {"analytic", "lut"}) {
        std::string sorted = headset_graph("foveated_raster", ", method: " + method);
        const std::string factors = "m: 0.05, blend_px: 6, s2: 2, s3: 4";
        sorted.replace(sorted.find(factors), factors.size(), fov.substr(2));
        std::string blended = sorted;
        blended.replace(blended.find("method: "), 8, "layer_tiles: blended, method: ");
        INFO(method);
        CHECK(same(test::run_graph(sorted, {}, 1, panel).at("panel"), test::run_graph(blended, {}, 1, panel).at("panel")) == 0);
      }
      const std::string dof = ", samples: disc, focus_mm: 150", eye = ", layers: " + layers + (layers == "4" ? ", s4: 6" : "") + gaze;
      CHECK(same(test::run_graph(dof_layers_graph(eye, dof, 8, band), {}, 1, panel).at("eye"),
                 test::run_graph(dof_layers_graph(eye, dof + ", layer_tiles: blended", 8, band), {}, 1, panel).at("eye")) ==
            0);
    }
}
