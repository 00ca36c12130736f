// foveated_raster against a full-resolution render of the same eye, on lavapipe with validation.
#include <catch2/catch.hpp>

#include <cmath>

#include "../support/reference.hpp"
#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "graph/params.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "passes/builtin.hpp"
#include "passes/foveated_raster/layers.hpp"
#include "scene/scene.hpp"

using namespace vrg;

namespace {

constexpr int W = 768, H = 432;

std::string foveated_graph(const std::string& fovea_params, const std::string& full_params = "") {
  return "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: single, tessellation: 8}\npasses:\n"
         "  - {name: full, type: raster, out: {color: full}, params: {" + full_params + "}}\n"
         "  - {name: fov, type: foveated_raster, out: {dst: fov}, params: {" + fovea_params + "}}\n"
         "outputs: [full, fov]\n";
}

const std::vector<std::string> kSmallDisplay{"display.resolution=[768,432]"};

// The plan the pass used, recomputed from the same parameters (the pass and this test call one planner).
optics::FoveationPlan plan_for(double m, const std::vector<double>& s, double blend) {
  Diagnostics d;
  auto profile = optics::load_profile("guenter_1080p_590mm", graph::default_config_dirs(),
                                      {{"resolution", YAML::Load("[768, 432]"), {}}}, d);
  REQUIRE(profile);
  graph::ParamSet p;
  p.set("m", m);
  p.set("w0", 1.0 / 48.0);
  p.set("layers", (long long)(s.size()));
  p.set("scheme", std::string("guenter"));
  p.set("blend_px", blend);
  const char* names[] = {"s2", "s3", "s4"};
  for (size_t i = 1; i < s.size(); ++i) p.set(names[i - 1], s[i]);
  return passes::foveated_layers(p, *profile, Extent{W, H});
}

std::string params(double m, const std::vector<double>& s, double blend) {
  std::string out = "m: " + std::to_string(m) + ", layers: " + std::to_string(s.size()) + ", blend_px: " + std::to_string(blend);
  const char* names[] = {"s2", "s3", "s4"};
  for (size_t i = 1; i < s.size(); ++i) out += ", " + std::string(names[i - 1]) + ": " + std::to_string(s[i]);
  return out;
}

}  // namespace

TEST_CASE("foveated_raster equals the full-resolution render bit for bit inside the inner layer") {
  const double m = 0.05, blend = 8;
  const std::vector<double> s{1, 2, 4};
  const optics::FoveationPlan plan = plan_for(m, s, blend);
  REQUIRE(plan.layers.size() == 3);
  const optics::LayerPlan& fovea = plan.layers[0];
  // Forward, and deferred (each layer shaded from its own G-buffer) against a deferred full render.
  for (const std::string deferred : {"off", "on"}) {
    const std::string d = "deferred: " + deferred;
    const auto out = test::run_graph(foveated_graph(params(m, s, blend) + ", " + d, d), {}, 1, kSmallDisplay);
    const io::ImageF &full = out.at("full"), &fov = out.at("fov");
    size_t compared = 0, identical = 0;
    double worst_ulps = 0;
    // Outside the blend band, which lies inside the square's edges (edges on the display border are not blended).
    for (int y = fovea.y0 + int(blend) + 1; y < fovea.y1 - int(blend) - 1; ++y)
      for (int x = fovea.x0 + int(blend) + 1; x < fovea.x1 - int(blend) - 1; ++x)
        for (int c = 0; c < 3; ++c) {
          const double a = full.at(uint32_t(x), uint32_t(y), c), b = fov.at(uint32_t(x), uint32_t(y), c);
          ++compared;
          identical += a == b;
          worst_ulps = std::max(worst_ulps, std::fabs(a - b) / test::half_ulp(a));
        }
    INFO(d << ": " << compared << " values inside the fovea, " << identical << " identical, worst " << worst_ulps
           << " half ulp");
    REQUIRE(compared > 3000);
    // The fovea is the full-resolution render drawn over its square only (same projection, same viewport): bit
    // for bit the same pixels.
    CHECK(identical == compared);
  }
}

TEST_CASE("each outer layer draws the scene's fixed tessellation over its sampling factor") {
  // Factors 1, 2, 4 with the scene at level 8: layer_tessellation scaled draws the layers at 8, 4 and 2
  // (scene::layer_tessellation). So where the composite shows one layer alone, it equals the same plan drawn
  // with the scene at that layer's level and layer_tessellation same, bit for bit; and the fovea keeps level 8.
  const double m = 0.05, blend = 8;
  const std::vector<double> s{1, 2, 4};
  auto graph = [&](int level, const std::string& mode) {
    return "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: single, tessellation: " + std::to_string(level) +
           "}\npasses:\n  - {name: fov, type: foveated_raster, out: {dst: fov}, params: {" + params(m, s, blend) +
           ", layer_tessellation: " + mode + "}}\noutputs: [fov]\n";
  };
  const io::ImageF scaled = test::run_graph(graph(8, "scaled"), {}, 1, kSmallDisplay).at("fov");
  const optics::FoveationPlan plan = plan_for(m, s, blend);
  REQUIRE(plan.layers.size() == 3);
  // The pixels only layer i shows: inside its square (less the blend band) and outside the next inner square.
  auto alone = [&](size_t i, int x, int y) {
    const optics::LayerPlan& l = plan.layers[i];
    const int b = i + 1 < plan.layers.size() ? int(blend) + 1 : 0;
    const bool inside = x >= l.x0 + b && x < l.x1 - b && y >= l.y0 + b && y < l.y1 - b;
    if (i == 0) return inside;
    const optics::LayerPlan& in = plan.layers[i - 1];
    return inside && !(x >= in.x0 && x < in.x1 && y >= in.y0 && y < in.y1);
  };
  io::ImageF unscaled;  // the fovea's level, 8, in every layer
  for (size_t i = 0; i < 3; ++i) {
    const int level = scene::layer_tessellation(8, plan.layers[i].sampling_factor);
    CHECK(level == 8 / int(s[i]));
    const io::ImageF same = test::run_graph(graph(level, "same"), {}, 1, kSmallDisplay).at("fov");
    if (i == 0) unscaled = same;
    size_t compared = 0, identical = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (alone(i, x, y))
          for (int c = 0; c < 3; ++c, ++compared)
            identical += scaled.at(uint32_t(x), uint32_t(y), c) == same.at(uint32_t(x), uint32_t(y), c);
    INFO("layer " << i << " at level " << level << ": " << identical << " of " << compared << " values identical");
    REQUIRE(compared > 1000);
    CHECK(identical == compared);
  }
  CHECK(unscaled.data != scaled.data);  // the outer layers did change
}

TEST_CASE("foveated_raster periphery error decreases as the sampling factors decrease") {
  const double m = 0.05;
  double previous_mean = 1e30;
  for (const std::vector<double>& s : {std::vector<double>{1, 4, 8}, std::vector<double>{1, 2, 4}, std::vector<double>{1, 1.5, 2}}) {
    const auto out = test::run_graph(foveated_graph(params(m, s, 0)), {}, 1, kSmallDisplay);
    const optics::FoveationPlan plan = plan_for(m, s, 0);
    const optics::LayerPlan& fovea = plan.layers[0];
    const io::ImageF &full = out.at("full"), &fov = out.at("fov");
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (x >= fovea.x0 && x < fovea.x1 && y >= fovea.y0 && y < fovea.y1) continue;
        for (int c = 0; c < 3; ++c) sum += std::fabs(full.at(uint32_t(x), uint32_t(y), c) - fov.at(uint32_t(x), uint32_t(y), c));
        n += 3;
      }
    const double mean = sum / double(n);
    INFO("factors 1, " << s[1] << ", " << s[2] << ": periphery mean abs error " << mean);
    CHECK(mean < previous_mean);
    CHECK(mean > 0);
    previous_mean = mean;
  }
}

TEST_CASE("foveated_raster on the distortion render target equals raster on it inside the fovea") {
  // Both widen the eye's frustum to the field the lens warp samples (target: distortion), at its size; the fovea
  // around the image centre must see the same rays.
  const std::string g =
      "vrgraph: 1\ndisplay: rift_cv1\nscene: {preset: single, tessellation: 8, backdrop: true}\npasses:\n"
      "  - {name: full, type: raster, out: {color: full}, params: {eye: left, target: distortion}}\n"
      "  - {name: fov, type: foveated_raster, out: {dst: fov}, params: {eye: left, target: distortion, m: 0.0275, "
      "blend_px: 4}}\noutputs: [full, fov]\n";
  const auto out = test::run_graph(g, {}, 1, {"display.resolution=[432,240]"});
  const io::ImageF &full = out.at("full"), &fov = out.at("fov");
  Diagnostics d;
  auto profile = optics::load_profile("rift_cv1", graph::default_config_dirs(), {{"resolution", YAML::Load("[432, 240]"), {}}}, d);
  REQUIRE(profile);
  const Extent want = optics::render_size_for_distortion(*profile, optics::lens_warp(*profile), optics::Eye::left);
  CHECK(full.extent() == want);
  CHECK(fov.extent() == want);
  CHECK(want.width > 216);  // wider than the 216x240 viewport
  size_t compared = 0, identical = 0;
  double worst_ulps = 0;
  for (uint32_t y = want.height / 2 - 8; y < want.height / 2 + 8; ++y)
    for (uint32_t x = want.width / 2 - 8; x < want.width / 2 + 8; ++x)
      for (int c = 0; c < 3; ++c) {
        const double a = full.at(x, y, c), b = fov.at(x, y, c);
        ++compared;
        identical += a == b;
        worst_ulps = std::max(worst_ulps, std::fabs(a - b) / test::half_ulp(a));
      }
  INFO(compared << " values at the centre, " << identical << " identical, worst " << worst_ulps << " half ulp");
  CHECK(identical == compared);
}

TEST_CASE("foveated_raster composites a linear view depth that equals raster's in the fovea") {
  const double m = 0.05, blend = 8;
  const std::vector<double> s{1, 2, 4};
  const std::string g = "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: single, tessellation: 8, backdrop: true}\n"
                        "passes:\n  - {name: full, type: raster, out: {color: c, view_depth: full}}\n"
                        "  - {name: fov, type: foveated_raster, out: {dst: f, view_depth: fov}, params: {" +
                        params(m, s, blend) + "}}\noutputs: [full, fov]\n";
  const auto out = test::run_graph(g, {}, 1, kSmallDisplay);
  const io::ImageF &full = out.at("full"), &fov = out.at("fov");
  REQUIRE(fov.extent() == full.extent());
  const optics::FoveationPlan plan = plan_for(m, s, blend);
  const optics::LayerPlan& fovea = plan.layers[0];
  double worst_fovea = 0, sum = 0;
  size_t inside = 0, far_off = 0, off_edge = 0;
  for (uint32_t y = 0; y < uint32_t(H); ++y)
    for (uint32_t x = 0; x < uint32_t(W); ++x) {
      const double a = full.at(x, y, 0), b = fov.at(x, y, 0), rel = std::fabs(a - b) / a;
      const bool in_fovea = int(x) > fovea.x0 + blend && int(x) < fovea.x1 - blend - 1 && int(y) > fovea.y0 + blend &&
                            int(y) < fovea.y1 - blend - 1;
      if (in_fovea) {
        worst_fovea = std::max(worst_fovea, rel);
        ++inside;
      }
      sum += std::min(rel, 1.0);
      if (rel <= 0.05) continue;
      ++far_off;
      // Off by more than 5%: only next to a depth edge of the full render, within the outer layer's texel (4 px)
      // and the bilinear footprint.
      bool edge = false;
      for (int dy = -5; dy <= 5 && !edge; ++dy)
        for (int dx = -5; dx <= 5 && !edge; ++dx) {
          const int qx = int(x) + dx, qy = int(y) + dy;
          if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
          edge = std::fabs(full.at(uint32_t(qx), uint32_t(qy), 0) - a) > 0.05 * a;
        }
      off_edge += !edge;
    }
  const double mean = sum / (W * H);
  INFO("fovea: " << inside << " pixels, worst relative error " << worst_fovea << "; whole image: mean " << mean << ", "
                 << far_off << " pixels off by more than 5%, " << off_edge << " of them away from a depth edge");
  REQUIRE(inside > 1000);
  CHECK(worst_fovea == 0);  // the full render's own pixels
  // The periphery is upsampled: smooth surfaces interpolate closely, and only depth edges move.
  CHECK(mean < 0.01);
  CHECK(off_edge == 0);
}

TEST_CASE("leaving out the hidden texels changes no pixel of the composite, the view depth or a distortion") {
  // Each coarse layer skips the texels the next finer layer covers at full weight (optics::hidden_texels). No
  // reader takes them, so every output must be bit for bit the same with and without: the composited color and
  // view depth, and a distortion pass that reads the layers themselves. Forward and deferred shading, the gaze at
  // the centre and near a corner, every depth mapping's background (reversed_infinite's view depth is infinite).
  for (const std::string shading : {"deferred: off", "deferred: on"})
    for (const std::string gaze : {"", "gaze: [40, 50], "}) {
      auto graph = [&](bool skip) {
        const std::string p = "m: 0.05, layers: 3, s2: 2, s3: 4, eye: left, depth: reversed_infinite, blend_px: 6, " + gaze + shading +
                              ", skip_hidden: " + (skip ? "true" : "false");
        return "vrgraph: 1\ndisplay: rift_cv1\nscene: {preset: ee267, tessellation: 6, backdrop: true, shading_cost: 2}\n"
               "passes:\n"
               "  - {name: a, type: foveated_raster, out: {dst: color, view_depth: z}, params: {" + p + "}}\n"
               "  - {name: b, type: foveated_raster, out: {dst: eye}, params: {" + p + ", target: distortion}}\n"
               "  - {name: r, type: raster, out: {color: right}, params: {eye: right, target: distortion}}\n"
               "  - {name: d, type: distort, in: {left: eye, right: right}, out: {dst: panel}, params: {target: distortion}}\n"
               "outputs: [color, z, panel]\n";
      };
      const std::vector<std::string> small{"display.resolution=[864,480]"};
      // Both coarse layers of both passes have texels to leave out.
      Diagnostics d;
      const auto compiled = graph::compile_graph_text(graph(true), "<g>", small, passes::builtin_registry(), d);
      REQUIRE(compiled);
      for (const std::string pass : {"a", "b"}) {
        const graph::PlannedPass& fp = compiled->passes.at(size_t(compiled->find_pass(pass)));
        const auto plan = passes::foveated_layers(fp.params, *compiled->display_profile,
                                                  compiled->resources[size_t(fp.outputs.at("dst"))].size);
        REQUIRE(plan.layers.size() == 3);
        for (size_t i = 1; i < 3; ++i) CHECK(!optics::hidden_texels(plan.layers[i], plan.layers[i - 1], 6).empty());
      }
      const auto on = test::run_graph(graph(true), {}, 1, small), off = test::run_graph(graph(false), {}, 1, small);
      for (const std::string name : {"color", "z", "panel"}) {
        const io::ImageF &x = on.at(name), &y = off.at(name);
        REQUIRE(x.data.size() == y.data.size());
        size_t differ = 0;
        for (size_t i = 0; i < x.data.size(); ++i) differ += !(x.data[i] == y.data[i]);  // infinities compare equal
        INFO(shading << ", gaze " << gaze << ", " << name << ": " << differ << " of " << x.data.size() << " values differ");
        CHECK(differ == 0);
      }
    }
}

TEST_CASE("the composite's blocked upsample gives the general kernel's values bit for bit") {
  // Where a coarse layer blends nothing, the composite writes rows of 8 pixels from a window of its texels, each
  // pixel comparing only the texels the bounds on its texels per pixel allow (shaders/upsample_row.glsl);
  // `upsample: general` runs the blending kernel at every pixel instead. Both evaluate each pixel with the same
  // arithmetic, so the images must be identical: at the real panel size with the optimised factors (2.23 and 4.80,
  // windows of 6 and 4 texels), at gazes that move the squares across fractional texel phases and clip them at the border, for
  // the color and the view depth (layers read a row at a time are also what the display step writes).
  // At [-200, 540] the fovea's square is off the image at the rest gaze, so the plan's finest layer is a coarse one,
  // whose blend band (up to four rectangles) its general kernel writes.
  for (const std::string gaze :
       {"", ", gaze: [701, 333]", ", gaze: [1900, 15]", ", gaze: [-150, 1200]", ", gaze: [-200, 540]"}) {
    auto graph = [&](const std::string& upsample) {
      return "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: ee267, tessellation: 8, backdrop: true}\n"
             "passes:\n  - {name: fov, type: foveated_raster, out: {dst: eye, view_depth: z}, params: {m: 0.0275, "
             "upsample: " + upsample + gaze + "}}\noutputs: [eye, z]\n";
    };
    const auto blocked = test::run_graph(graph("blocked"));
    const auto general = test::run_graph(graph("general"));
    for (const char* image : {"eye", "z"}) {
      const io::ImageF& a = blocked.at(image);
      const io::ImageF& b = general.at(image);
      size_t differ = 0;
      for (size_t i = 0; i < a.data.size(); ++i)
        differ += a.data[i] != b.data[i];  // an infinite background depth equals itself
      INFO("gaze" << gaze << ", " << image << ": " << differ << " of " << a.data.size() << " values differ");
      CHECK(a.width == 1920);
      CHECK(differ == 0);
    }
  }
}
