// The raster pass against a CPU rasterization of the same tessellated mesh (tests/support/cpu_raster.hpp) and a
// CPU evaluation of the Blinn-Phong formula (docs/shading.md), on lavapipe with validation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "../support/cpu_raster.hpp"
#include "../support/reference.hpp"
#include "gpu_fixture.hpp"
#include "gpu/context.hpp"
#include "graph/context.hpp"
#include "optics/profile.hpp"
#include "passes/builtin.hpp"
#include "passes/raster/camera.hpp"
#include "scene/scene.hpp"
#include "scene/teapot.hpp"

using namespace vrg;

namespace {

constexpr int W = 192, H = 108, kLevel = 8;

std::string raster_graph(const std::string& preset, const std::string& eye, const std::string& shading,
                         const std::string& prepass = "auto", const std::string& deferred = "auto") {
  return "vrgraph: 1\ndisplay: desktop_1080p_600mm\nscene: {preset: " + preset + ", tessellation: " +
         std::to_string(kLevel) + "}\npasses:\n  - {name: r, type: raster, out: {color: color, view_depth: z}, "
         "params: {eye: " + eye + ", shading: " + shading + ", depth_prepass: " + prepass + ", deferred: " + deferred +
         ", size: [" +
         std::to_string(W) + ", " + std::to_string(H) + "]}}\noutputs: [color, z]\n";
}

struct Reference {
  scene::Scene scene;
  passes::EyeCamera cam;
  scene::Mesh mesh;
  glm::dmat4 model;
};

Reference reference(const std::string& preset, optics::Eye eye, size_t object) {
  Reference r;
  r.scene = scene::make_preset(preset);
  Diagnostics d;
  auto profile = optics::load_profile("desktop_1080p_600mm", graph::default_config_dirs(), d);
  REQUIRE(profile);
  r.cam = passes::eye_camera(r.scene, *profile, eye, optics::DepthMode::reversed);
  r.mesh = scene::tessellate_teapot(kLevel);
  r.model = scene::object_model(r.scene.objects[object], 0, r.scene.frame_time_s);
  return r;
}

// Blinn-Phong straight from docs/shading.md, two-sided like the shader.
glm::dvec3 blinn_phong(const scene::Scene& s, const scene::Material& m, const glm::dvec3& eye, const glm::dvec3& p,
                       glm::dvec3 n) {
  const glm::dvec3 v = glm::normalize(eye - p);
  if (glm::dot(n, v) < 0) n = -n;
  glm::dvec3 c = m.emission + m.ambient * s.ambient_light;
  for (const scene::PointLight& l : s.lights) {
    const double dist = glm::length(l.position - p);
    const glm::dvec3 L = (l.position - p) / dist;
    const glm::dvec3 h = glm::normalize(L + v);
    const double att = 1.0 / (l.kc + l.kl * dist + l.kq * dist * dist);
    c += att * (m.diffuse * std::max(0.0, glm::dot(n, L)) + m.specular * std::pow(std::max(0.0, glm::dot(n, h)), m.shininess)) *
         l.color;
  }
  return c;
}

std::vector<glm::vec3> world(const Reference& r, const std::vector<glm::vec3>& v, double w) {
  std::vector<glm::vec3> out;
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(r.model)));
  for (const glm::vec3& x : v)
    out.push_back(w == 1 ? glm::vec3(r.model * glm::dvec4(x, 1.0)) : glm::vec3(glm::normalize(normal * glm::dvec3(x))));
  return out;
}

// Pixels whose 3x3 neighbourhood is covered by one triangle on the CPU: away from every edge, where the GPU and CPU
// must agree to rounding.
std::vector<size_t> interior(const test::RasterImage& img) {
  std::vector<size_t> out;
  for (int y = 1; y < H - 1; ++y)
    for (int x = 1; x < W - 1; ++x) {
      bool same = img.covered[img.at(x, y)];
      for (int dy = -1; dy <= 1 && same; ++dy)
        for (int dx = -1; dx <= 1 && same; ++dx) same = img.triangle[img.at(x + dx, y + dy)] == img.triangle[img.at(x, y)];
      if (same) out.push_back(img.at(x, y));
    }
  return out;
}

}  // namespace

TEST_CASE("the rasterized teapot silhouette matches a CPU rasterization of the same mesh") {
  for (const auto& [eye_name, eye] : {std::pair{"mono", optics::Eye::mono}, std::pair{"left", optics::Eye::left},
                                      std::pair{"right", optics::Eye::right}}) {
    const auto out = test::run_graph(raster_graph("single", eye_name, "phong"));
    const Reference r = reference("single", eye, 0);
    const auto cpu = test::rasterize(r.mesh, r.cam.projection * r.cam.view * r.model, W, H, test::DepthCompare::greater);
    std::vector<bool> gpu(size_t(W) * H);
    for (size_t i = 0; i < gpu.size(); ++i) gpu[i] = out.at("z").data[i] < r.scene.camera.far_mm;
    const double iou = test::intersection_over_union(gpu, cpu.covered);
    size_t covered = 0;
    for (bool b : cpu.covered) covered += b;
    INFO(eye_name << ": IoU " << iou << " over " << covered << " covered pixels");
    CHECK(covered > size_t(W * H / 5));
    CHECK(iou >= 0.99);
  }
}

TEST_CASE("view_depth is the CPU view depth inside the silhouette") {
  // Forward the view depth is an attachment of the draw; deferred the G-buffer carries it to the shading step.
  for (const std::string deferred : {"off", "on"}) {
  const auto out = test::run_graph(raster_graph("single", "mono", "phong", "off", deferred));
  const Reference r = reference("single", optics::Eye::mono, 0);
  std::vector<glm::vec3> depth_attr;
  for (const glm::vec3& p : r.mesh.positions)
    depth_attr.emplace_back(float(-(r.cam.view * r.model * glm::dvec4(p, 1.0)).z), 0.0f, 0.0f);
  const auto cpu = test::rasterize(r.mesh, r.cam.projection * r.cam.view * r.model, W, H, test::DepthCompare::greater,
                                   depth_attr);
  double worst = 0;
  const auto px = interior(cpu);
  REQUIRE(px.size() > 300);
  for (size_t i : px) worst = std::max(worst, std::fabs(out.at("z").data[i] - cpu.attribute[i].x) / cpu.attribute[i].x);
  INFO("deferred " << deferred << ": max relative error " << worst << " over " << px.size() << " interior pixels");
  CHECK(worst < 1e-6);  // float32 interpolation of a depth near 90 mm
  }
}

TEST_CASE("Blinn-Phong colors match the CPU formula for Phong Gouraud and flat shading") {
  // Tolerance, relative to 0.01 + the expected value, at every pixel inside one triangle's interior: 2e-3, about four
  // rgba16f rounding steps (2^-11 relative each); measured max 9.4e-4 (Phong), 9.1e-4 (Gouraud), 9.5e-4 (flat),
  // median 3.5e-4.
  // The rest is float32 arithmetic and interpolation, which a shininess of 120 amplifies in highlights.
  // With the depth prepass on, or deferred (a G-buffer, then one shading per pixel), each pixel is shaded once, by
  // the surface nearest the eye, and a two-sided surface seen from behind (the teapot's inside) still shades the
  // side facing the eye: the same reference holds.
  struct Case {
    std::string shading, prepass, deferred;
  };
  const Case cases[] = {{"phong", "off", "off"}, {"gouraud", "off", "off"}, {"flat", "off", "off"},
                        {"phong", "on", "off"},  {"gouraud", "on", "off"},  {"flat", "on", "off"},
                        {"phong", "off", "on"},  {"flat", "off", "on"}};
  for (const auto& [shading, prepass, deferred] : cases) {
    // The single preset: one teapot large on screen, so many pixels lie inside one triangle. With several objects
    // each is rasterized and the nearest kept.
    const auto out = test::run_graph(raster_graph("single", "mono", shading, prepass, deferred));
    const Reference base = reference("single", optics::Eye::mono, 0);
    std::vector<double> errors;
    size_t samples = 0;
    std::vector<glm::dvec3> expect(size_t(W) * H, glm::dvec3(0));
    std::vector<double> nearest(size_t(W) * H, -1.0);
    std::vector<size_t> inside;
    for (size_t o = 0; o < base.scene.objects.size(); ++o) {
      const Reference r = reference("single", optics::Eye::mono, o);
      const glm::dmat4 mvp = r.cam.projection * r.cam.view * r.model;
      const auto pos = world(r, r.mesh.positions, 1), nrm = world(r, r.mesh.normals, 0);
      const scene::Material& m = r.scene.objects[o].material;
      std::vector<glm::vec3> gouraud;
      for (size_t v = 0; v < pos.size(); ++v)
        gouraud.push_back(glm::vec3(blinn_phong(r.scene, m, r.cam.eye_world, glm::dvec3(pos[v]), glm::dvec3(nrm[v]))));
      const auto p_img = test::rasterize(r.mesh, mvp, W, H, test::DepthCompare::greater, pos);
      const auto n_img = test::rasterize(r.mesh, mvp, W, H, test::DepthCompare::greater, nrm);
      const auto g_img = test::rasterize(r.mesh, mvp, W, H, test::DepthCompare::greater, gouraud);
      for (size_t i : interior(p_img)) {
        if (p_img.depth[i] <= nearest[i]) continue;
        nearest[i] = p_img.depth[i];
        const size_t t = size_t(p_img.triangle[i]);
        const glm::dvec3 a = pos[r.mesh.indices[3 * t]], b = pos[r.mesh.indices[3 * t + 1]], c = pos[r.mesh.indices[3 * t + 2]];
        const glm::dvec3 face = glm::normalize(glm::cross(b - a, c - a));  // flat: the triangle's own normal
        expect[i] = shading == "gouraud" ? g_img.attribute[i]
                                         : blinn_phong(r.scene, m, r.cam.eye_world, p_img.attribute[i],
                                                       shading == "flat" ? face : glm::normalize(n_img.attribute[i]));
        inside.push_back(i);
      }
    }
    std::sort(inside.begin(), inside.end());
    inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
    const io::ImageF& img = out.at("color");
    for (size_t i : inside) {
      double e = 0;
      for (int c = 0; c < 3; ++c) e = std::max(e, std::fabs(img.data[4 * i + size_t(c)] - expect[i][c]) / (1e-2 + expect[i][c]));
      errors.push_back(e);
      ++samples;
    }
    REQUIRE(samples > 200);
    std::sort(errors.begin(), errors.end());
    INFO(shading << ", depth prepass " << prepass << ", deferred " << deferred << ": " << samples << " interior pixels, median relative error " << errors[errors.size() / 2]
                 << ", 99th percentile " << errors[errors.size() * 99 / 100] << ", max " << errors.back());
    CHECK(errors[errors.size() / 2] < 1e-3);
    CHECK(errors.back() <= 2e-3);
  }
}

TEST_CASE("IPD 0 renders identical left and right eyes and a nonzero IPD does not") {
  const std::string g = "vrgraph: 1\ndisplay: desktop_1080p_600mm\nscene: {preset: ee267, tessellation: 4}\npasses:\n"
                        "  - {name: l, type: raster, out: {color: a}, params: {eye: left, size: [96, 54]}}\n"
                        "  - {name: r, type: raster, out: {color: b}, params: {eye: right, size: [96, 54]}}\n"
                        "outputs: [a, b]\n";
  const auto zero = test::run_graph(g, {}, 1, {"display.ipd_mm=0"});
  CHECK(zero.at("a").data == zero.at("b").data);
  const auto normal = test::run_graph(g);
  CHECK(normal.at("a").data != normal.at("b").data);
}

TEST_CASE("the depth prepass keeps the nearest surface of a scene with overlapping teapots and a backdrop") {
  // Where two surfaces cover a pixel the equal test after the prepass keeps the nearest, as the plain depth test
  // does; both eyes, every depth mapping, and a foveated render whose layers each have their own prepass. The one
  // difference is a tie: two surfaces with the same depth-buffer value at a pixel both pass the equal test and the
  // later one drawn wins, where the plain test keeps the earlier. Such pixels are rare and both surfaces lie at the
  // same depth to the depth buffer's precision, checked here by their linear view depths.
  for (const std::string depth : {"reversed", "standard", "reversed_infinite"}) {
    auto graph = [&](const std::string& prepass) {
      return "vrgraph: 1\ndisplay: desktop_1080p_600mm\nscene: {preset: ee267, tessellation: 6, backdrop: true, "
             "shading_cost: 2}\npasses:\n"
             "  - {name: l, type: raster, out: {color: a, view_depth: za}, params: {eye: left, size: [160, 90], depth: " +
             depth + ", depth_prepass: " + prepass + "}}\n"
             "  - {name: f, type: foveated_raster, out: {dst: b, view_depth: zb}, params: {eye: right, layers: 3, "
             "m: 0.0275, depth: " + depth + ", depth_prepass: " + prepass + "}}\n"
             "outputs: [a, za, b, zb]\n";
    };
    const std::vector<std::string> panel{"display.resolution=[640,360]"};
    // The prepass is a pipeline of its own per renderer: one for the raster pass, one per layer (3 on this panel).
    gpu::Context& ctx = test::test_context();
    const auto before = ctx.creation_counts().pipelines;
    const auto on = test::run_graph(graph("on"), {}, 1, panel);
    const auto with_prepass = ctx.creation_counts().pipelines - before;
    const auto off = test::run_graph(graph("off"), {}, 1, panel);
    const auto without = ctx.creation_counts().pipelines - before - with_prepass;
    INFO("depth " << depth);
    CHECK(with_prepass - without == 4);
    for (const auto& [color, z] : {std::pair{"a", "za"}, std::pair{"b", "zb"}}) {
      const io::ImageF &c_on = on.at(color), &c_off = off.at(color), &z_on = on.at(z), &z_off = off.at(z);
      size_t differ = 0;
      double worst_tie = 0;
      for (size_t p = 0; p < z_on.data.size(); ++p) {
        bool same = z_on.data[p] == z_off.data[p];
        for (size_t c = 0; c < 4; ++c) same = same && c_on.data[4 * p + c] == c_off.data[4 * p + c];
        if (same) continue;
        ++differ;
        worst_tie = std::max(worst_tie, std::fabs(double(z_on.data[p]) - z_off.data[p]) / z_off.data[p]);
      }
      INFO(color << ": " << differ << " of " << z_on.data.size() << " pixels differ, view depths within "
                 << worst_tie << " relative");
      CHECK(differ * 10000 <= z_on.data.size());  // at most 1 in 10^4
      CHECK(worst_tie <= 1e-6);                   // a few float32 steps: the same depth-buffer value
    }
  }
}

TEST_CASE("deferred shading draws what forward shading draws, in raster and in every foveated layer") {
  // The G-buffer holds the fragment shader's own inputs (the interpolated world position and normal, the view
  // depth) in float32, and the compute step runs the same Blinn-Phong on them, so the images agree to the last
  // rgba16f step wherever a surface is drawn; the background is the forward pass's clear values. Every depth
  // mapping, a textured backdrop (procedural texture on) and overlapping teapots; the right eye foveated.
  for (const std::string depth : {"reversed", "standard", "reversed_infinite"}) {
    auto graph = [&](const std::string& deferred) {
      return "vrgraph: 1\ndisplay: desktop_1080p_600mm\nscene: {preset: ee267, tessellation: 6, backdrop: true, "
             "shading_cost: 2}\npasses:\n"
             "  - {name: l, type: raster, out: {color: a, view_depth: za}, params: {eye: left, size: [160, 90], depth: " +
             depth + ", deferred: " + deferred + "}}\n"
             "  - {name: f, type: foveated_raster, out: {dst: b, view_depth: zb}, params: {eye: right, layers: 3, "
             "m: 0.0275, depth: " + depth + ", deferred: " + deferred + "}}\n"
             "  - {name: n, type: raster, out: {color: c}, params: {eye: left, size: [160, 90], depth: " + depth +
             ", shading: flat, deferred: " + deferred + "}}\n"
             "outputs: [a, za, b, zb, c]\n";
    };
    const std::vector<std::string> panel{"display.resolution=[640,360]"};
    const auto on = test::run_graph(graph("on"), {}, 1, panel), off = test::run_graph(graph("off"), {}, 1, panel);
    for (const std::string name : {"a", "za", "b", "zb", "c"}) {
      const io::ImageF &x = on.at(name), &y = off.at(name);
      REQUIRE(x.data.size() == y.data.size());
      size_t identical = 0;
      double worst = 0;
      for (size_t i = 0; i < x.data.size(); ++i) {
        identical += x.data[i] == y.data[i];
        worst = std::max(worst, std::fabs(double(x.data[i]) - y.data[i]) / test::half_ulp(y.data[i]));
      }
      INFO("depth " << depth << ", image " << name << ": " << identical << " of " << x.data.size()
                    << " values identical, worst " << worst << " half ulp");
      CHECK(worst <= 1.0);
      CHECK(identical * 100 >= x.data.size() * 99);  // at most 1 value in 100 one step apart
    }
  }
}

TEST_CASE("deferred: auto shades foveation layers deferred only for a covered, costly scene, and says so") {
  // The rule (docs/shading.md): phong or flat shading, a backdrop and at least 64 octaves, in foveation layers only.
  // `vrgraph check` prints the plan's note; the steps show the shading step.
  struct Case {
    std::string scene, params;
    bool deferred;
  };
  const Case cases[] = {{"backdrop: true, shading_cost: 64", "", true},
                        {"backdrop: true, shading_cost: 63", "", false},
                        {"backdrop: false, shading_cost: 64", "", false},
                        {"backdrop: true, shading_cost: 64", ", shading: gouraud", false},
                        {"backdrop: true, shading_cost: 64", ", deferred: off", false},
                        {"backdrop: false, shading_cost: 0", ", deferred: on", true}};
  for (const Case& c : cases) {
    const std::string g = "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: ee267, " + c.scene +
                          "}\npasses:\n  - {name: f, type: foveated_raster, out: {dst: x}, params: {m: 0.0275" +
                          c.params + "}}\n  - {name: r, type: raster, out: {color: y}" +
                          (c.params.empty() ? std::string("") : ", params: {" + c.params.substr(2) + "}") +
                          "}\noutputs: [x, y]\n";
    Diagnostics d;
    const auto plan = graph::compile_graph_text(g, "<g>", {}, passes::builtin_registry(), d);
    INFO(g << d.format());
    REQUIRE(plan);
    bool shading_step = false, raster_shades = false, noted = false;
    for (const graph::PlannedStep& s : plan->steps) {
      shading_step |= s.pass == plan->find_pass("f") && s.name == "layer0 shading";
      raster_shades |= s.pass == plan->find_pass("r") && s.name == "shade";
    }
    for (const std::string& n : plan->notes) noted |= n.find("pass 'f' shades its layers deferred") != std::string::npos;
    CHECK(shading_step == c.deferred);
    // A full render is deferred only when asked.
    CHECK(raster_shades == (c.params == ", deferred: on"));
    CHECK(noted == (c.deferred && c.params.empty()));
  }
}
