// The demo scene (docs/shading.md): teapot data and tessellation checked against an independent evaluation,
// presets against the numbers of docs/shading.md, the scene reader's messages, transforms, and the CPU rasterizer.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene.hpp"
#include "scene/teapot.hpp"
#include "../support/cpu_raster.hpp"

using namespace vrg;
using namespace vrg::scene;
using Patch = std::array<glm::dvec3, 16>;

namespace {

const double pi = std::acos(-1.0);

// De Casteljau evaluation (a different algorithm from the engine's Bernstein sums): rows along v, then along u.
glm::dvec3 de_casteljau(const Patch& cp, double u, double v) {
  auto curve = [](glm::dvec3 p[4], double t) {
    for (int r = 3; r > 0; --r)
      for (int k = 0; k < r; ++k) p[k] = glm::mix(p[k], p[k + 1], t);
    return p[0];
  };
  glm::dvec3 col[4];
  for (int i = 0; i < 4; ++i) {
    glm::dvec3 row[4] = {cp[size_t(4 * i)], cp[size_t(4 * i + 1)], cp[size_t(4 * i + 2)], cp[size_t(4 * i + 3)]};
    col[i] = curve(row, v);
  }
  return curve(col, u);
}

glm::dvec3 to_mm(const glm::dvec3& d) { return glm::dvec3(d.x, d.z, -d.y) * 10.0; }  // Z up to Y up, 10 mm/unit

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180 / pi;
}

// Vertex (i, j) of patch p at the given level (the documented layout).
size_t vertex(int p, int i, int j, int level) {
  return size_t(p) * size_t((level + 1) * (level + 1)) + size_t(i * (level + 1) + j);
}

// Vulkan perspective (y down, depth 0 at near and 1 at far), written from the definition: z_clip = A·z + B, w = −z.
glm::dmat4 vulkan_perspective(double vfov_deg, double aspect, double n, double f) {
  const double fy = 1 / std::tan(vfov_deg * pi / 360);
  glm::dmat4 m(0);
  m[0][0] = fy / aspect;
  m[1][1] = -fy;
  m[2][2] = f / (n - f);
  m[3][2] = n * f / (n - f);
  m[2][3] = -1;
  return m;
}

std::string first_error(const Diagnostics& d) { return d.all().empty() ? "" : format_diagnostic(d.all().front()); }

Diagnostics read(const std::string& yaml, const std::vector<SceneOverride>& overrides = {}) {
  Diagnostics diag;
  read_scene(YAML::Load(yaml)["scene"], "graph.yaml", overrides, diag);
  return diag;
}

}  // namespace

TEST_CASE("the embedded teapot data holds 32 patches of the data's control points") {
  const auto patches = teapot_patches();
  REQUIRE(patches.size() == 32);
  CHECK(patches[0][0] == glm::dvec3(1.4, 0.0, 2.4));    // point 1
  CHECK(patches[0][15] == glm::dvec3(0.0, -1.5, 2.4));  // point 16
  for (int k = 0; k < 4; ++k) {
    CHECK(patches[20][size_t(k)] == glm::dvec3(0, 0, 3.15));  // point 204: the lid knob's top
    CHECK(patches[28][size_t(k)] == glm::dvec3(0, 0, 0));     // point 270: the bottom centre
  }
}

TEST_CASE("the teapot parser names the line of a bad control point index") {
  const std::string text = "# comment\n1\n1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,17\n16\n" + [] {
    std::string s;
    for (int k = 0; k < 16; ++k) s += "0,0," + std::to_string(k) + "\n";
    return s;
  }();
  try {
    parse_teapot_patches(text, "t.txt");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "t.txt:3: error: teapot data: control point index 17 is outside 1..16");
  }
  CHECK(parse_teapot_patches(std::string(text).replace(text.find(",17"), 3, ",16"), "t.txt")[0][15].z == 15);
}

TEST_CASE("tessellation makes (level+1) squared vertices per patch and drops the zero-area pole triangles") {
  for (int level : {1, 4, 16}) {
    const Mesh m = tessellate_teapot(level);
    CHECK(m.positions.size() == size_t(32 * (level + 1) * (level + 1)));
    CHECK(m.normals.size() == m.positions.size());
    // 8 patches (lid knob, bottom) have one edge collapsed to a point: one triangle of each of its quads is empty.
    CHECK(m.triangle_count() == size_t(32 * 2 * level * level - 8 * level));
  }
  CHECK_THROWS_AS(tessellate_teapot(0), std::invalid_argument);
  CHECK_THROWS_AS(tessellate_teapot(65), std::invalid_argument);
}

TEST_CASE("every tessellated vertex lies on its Bezier patch") {
  const int level = 8;
  const Mesh m = tessellate_teapot(level);
  const auto patches = teapot_patches();
  double worst = 0;
  for (int p = 0; p < 32; ++p)
    for (int i = 0; i <= level; ++i)
      for (int j = 0; j <= level; ++j) {
        const glm::dvec3 expected = to_mm(de_casteljau(patches[size_t(p)], double(i) / level, double(j) / level));
        worst = std::max(worst, glm::length(glm::dvec3(m.positions[vertex(p, i, j, level)]) - expected));
      }
  CHECK(worst < 1e-4);  // mm: float storage of values up to 35 mm
}

TEST_CASE("normals are unit and agree with a finite-difference normal away from the poles") {
  const int level = 8;
  const Mesh m = tessellate_teapot(level);
  const auto patches = teapot_patches();
  const double h = 1e-6;
  double worst = 0;
  for (int p = 0; p < 32; ++p)
    for (int i = 0; i <= level; ++i)
      for (int j = 0; j <= level; ++j) {
        const glm::dvec3 n = m.normals[vertex(p, i, j, level)];
        REQUIRE(std::isfinite(n.x + n.y + n.z));
        REQUIRE(glm::length(n) == Approx(1).margin(1e-6));
        if ((p >= 20 && p < 24) || p >= 28) {
          if (i == 0) continue;  // the pole: its own test
        }
        const double u = std::clamp(double(i) / level, h, 1 - h), v = std::clamp(double(j) / level, h, 1 - h);
        const Patch& cp = patches[size_t(p)];
        const glm::dvec3 du = to_mm(de_casteljau(cp, u + h, v) - de_casteljau(cp, u - h, v));
        const glm::dvec3 dv = to_mm(de_casteljau(cp, u, v + h) - de_casteljau(cp, u, v - h));
        const glm::dvec3 fd = glm::cross(du, dv);
        worst = std::max(worst, std::min(angle_deg(n, fd), angle_deg(n, -fd)));  // the sign: the outward test
      }
  CHECK(worst < 0.05);
}

TEST_CASE("pole normals point along plus y on the lid knob and minus y at the bottom centre") {
  const int level = 6;
  const Mesh m = tessellate_teapot(level);
  for (int p = 20; p < 24; ++p)
    for (int j = 0; j <= level; ++j) {
      CHECK(glm::dvec3(m.positions[vertex(p, 0, j, level)]) == glm::dvec3(0, 31.5f, 0));
      CHECK(glm::length(glm::dvec3(m.normals[vertex(p, 0, j, level)]) - glm::dvec3(0, 1, 0)) < 1e-6);
      CHECK(glm::length(glm::dvec3(m.normals[vertex(p + 8, 0, j, level)]) - glm::dvec3(0, -1, 0)) < 1e-6);
    }
}

TEST_CASE("normals point away from the centre of each ring of the body handle and spout") {
  const int level = 8;
  const Mesh m = tessellate_teapot(level);
  // Patches whose rows i join into closed rings: body and lid (4 each around the axis), handle and spout (2 + 2).
  // The rim (0..3) and the spout's tip (18, 19) are left out: both are lips that roll over into the opening, so
  // their inner faces rightly look toward the ring's centre.
  const std::vector<std::vector<int>> rings{
      {4, 5, 6, 7}, {8, 9, 10, 11}, {12, 13}, {14, 15}, {16, 17}, {24, 25, 26, 27}};
  int checked = 0;
  for (const auto& group : rings)
    for (int i = 0; i <= level; ++i) {
      glm::dvec3 centre{0};
      for (int p : group)
        for (int j = 0; j <= level; ++j) centre += glm::dvec3(m.positions[vertex(p, i, j, level)]);
      centre /= double(group.size() * size_t(level + 1));
      for (int p : group)
        for (int j = 0; j <= level; ++j, ++checked) {
          const size_t k = vertex(p, i, j, level);
          CHECK(glm::dot(glm::dvec3(m.normals[k]), glm::dvec3(m.positions[k]) - centre) > 0);
        }
    }
  CHECK(checked == 18 * 9 * 9);
  // The knob top is nearly flat and the base a shallow dome, out is up and down; the base's outer row (i = level)
  // meets the body vertically, so its normals are horizontal.
  for (int p = 20; p < 24; ++p)
    for (int i = 0; i <= 2; ++i)
      for (int j = 0; j <= level; ++j) CHECK(m.normals[vertex(p, i, j, level)].y > 0.5f);
  for (int p = 28; p < 32; ++p)
    for (int i = 0; i < level; ++i)
      for (int j = 0; j <= level; ++j) CHECK(m.normals[vertex(p, i, j, level)].y < 0);
}

TEST_CASE("triangles wind counter-clockwise seen from the side their normals point to") {
  const Mesh m = tessellate_teapot(8);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::dvec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                     c = m.positions[m.indices[3 * t + 2]];
    const glm::dvec3 n = glm::dvec3(m.normals[m.indices[3 * t]]) + glm::dvec3(m.normals[m.indices[3 * t + 1]]) +
                         glm::dvec3(m.normals[m.indices[3 * t + 2]]);
    REQUIRE(glm::dot(glm::cross(b - a, c - a), n) > 0);
  }
}

TEST_CASE("the bounding box is the scaled extent of the teapot surface") {
  const Mesh m = tessellate_teapot(32);
  // The spout tip's extreme lies inside a patch, so it comes from a dense independent evaluation.
  double spout_x = 0;
  const auto patches = teapot_patches();
  for (int p = 16; p < 20; ++p)
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        spout_x = std::max(spout_x, de_casteljau(patches[size_t(p)], i / 200.0, j / 200.0).x);
  CHECK(spout_x == Approx(3.434).margin(1e-3));
  CHECK(m.bounds_min.x == Approx(-30.0).margin(1e-4));  // the handle's outer control points lie on the surface
  CHECK(m.bounds_max.x == Approx(10 * spout_x).margin(0.02));
  CHECK(m.bounds_min.y == 0.0f);                         // the base, data z = 0
  CHECK(m.bounds_max.y == 31.5f);                        // the knob, data z = 3.15
  CHECK(m.bounds_min.z == Approx(-20.0).margin(1e-4));   // the body's radius 2.0, data y
  CHECK(m.bounds_max.z == Approx(20.0).margin(1e-4));
}

TEST_CASE("the ee267 preset has the EE267 numbers of docs/shading.md") {
  const Scene s = make_preset("ee267");
  const std::vector<glm::dvec3> where{{-70, 10, 0}, {0, -30, 100}, {70, -10, -130}, {0, 60, -200}};
  REQUIRE(s.objects.size() == 4);
  for (size_t k = 0; k < 4; ++k) {
    CHECK(s.objects[k].position == where[k]);
    // Ambient 0.3 and diffuse 1 times the teapot's base color (presets.cpp).
    const glm::dvec3 base = s.objects[k].material.diffuse;
    CHECK(glm::all(glm::lessThanEqual(base, glm::dvec3(0.7))));
    CHECK(s.objects[k].material.ambient.x == Approx(0.3 * base.x));
    CHECK(s.objects[k].material.ambient.y == Approx(0.3 * base.y));
    CHECK(s.objects[k].material.ambient.z == Approx(0.3 * base.z));
    CHECK(s.objects[k].material.specular == glm::dvec3(1));
    CHECK(s.objects[k].material.shininess == 120);
  }
  CHECK(s.camera.eye == glm::dvec3(0, 0, 800));
  CHECK(s.camera.target == glm::dvec3(0));
  CHECK(s.camera.near_mm == 100);
  CHECK(s.camera.far_mm == 100000);
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].position == glm::dvec3(100, 100, 200));
  CHECK(s.ambient_light == glm::dvec3(1));
  CHECK(preset_names() == std::vector<std::string>{"ee267", "single"});
}

TEST_CASE("the single preset teapot spans about three quarters of a 16 by 9 view of 30 degrees") {
  const Scene s = make_preset("single");
  REQUIRE(s.objects.size() == 1);
  const int w = 320, h = 180;
  const glm::dmat4 mvp = vulkan_perspective(30, double(w) / h, s.camera.near_mm, s.camera.far_mm) *
                         glm::lookAt(s.camera.eye, s.camera.target, s.camera.up) * object_model(s.objects[0], 0, 1);
  const test::RasterImage img = test::rasterize(tessellate_teapot(16), mvp, w, h);
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (img.covered[img.at(x, y)]) {
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  // 64.3 mm of 85.7 mm visible at 90 mm (presets.cpp); the near half of the body bulges toward the eye.
  CHECK(double(x1 - x0 + 1) / w == Approx(0.75).margin(0.05));
  CHECK(double(y1 - y0 + 1) / h == Approx(0.70).margin(0.05));
  CHECK(x0 > 0);
  CHECK(x1 < w - 1);
  CHECK(y0 > 0);
  CHECK(y1 < h - 1);
}

TEST_CASE("an unknown preset is named with a did you mean") {
  CHECK_THROWS_WITH(make_preset("ee276"),
                    "unknown scene preset 'ee276' (did you mean 'ee267'?); presets: ee267, single");
  CHECK(first_error(read("scene:\n  preset: singel\n")) ==
        "graph.yaml:2:11: error: unknown scene preset 'singel' (did you mean 'single'?); presets: ee267, single");
}

TEST_CASE("the scene reader reports each bad key and value at its line and column") {
  CHECK(first_error(read("scene:\n  preset: ee267\n  shadin: flat\n")) ==
        "graph.yaml:3:3: error: unknown key 'shadin' in scene (did you mean 'shading'?); expected one of: preset, "
        "shading, tessellation, spin, frame_time_s, shading_cost, backdrop");
  CHECK(first_error(read("scene:\n  shading: flat\n")) ==
        "graph.yaml:2:3: error: scene has no 'preset'; presets: ee267, single");
  CHECK(first_error(read("scene:\n  preset: ee267\n  shading: gourad\n")) ==
        "graph.yaml:3:12: error: unknown shading 'gourad' (did you mean 'gouraud'?); expected one of: phong, "
        "gouraud, flat");
  CHECK(first_error(read("scene:\n  preset: ee267\n  tessellation: 65\n")) ==
        "graph.yaml:3:17: error: scene tessellation must be a whole number from 1 to 64 or 'auto', got '65'");
  CHECK(first_error(read("scene:\n  preset: ee267\n  tessellation: [4]\n")) ==
        "graph.yaml:3:17: error: scene tessellation must be a whole number from 1 to 64 or 'auto', got a list");
  CHECK(first_error(read("scene:\n  preset: ee267\n  spin: fast\n")) ==
        "graph.yaml:3:9: error: scene spin (degrees per second) must be a finite number, got 'fast'");
  CHECK(first_error(read("scene:\n  preset: ee267\n  frame_time_s: 0\n")) ==
        "graph.yaml:3:17: error: scene frame_time_s must be positive, got '0'");
  CHECK(first_error(read("scene: [ee267]\n")) ==
        "graph.yaml:1:8: error: scene must be a mapping with a 'preset', got a list");
  CHECK(read("scene:\n  preset: ee267\n  shadin: x\n  tessellation: 0\n  spin: fast\n").error_count() == 3);
}

TEST_CASE("scene overrides replace the file's values and report at their --set text") {
  Diagnostics diag;
  const std::vector<SceneOverride> sets{{"shading", YAML::Node("flat"), {"--set scene.shading=flat", 0, 0}},
                                        {"spin", YAML::Node(30), {"--set scene.spin=30", 0, 0}}};
  const auto s = read_scene(YAML::Load("preset: ee267\nshading: gouraud\ntessellation: auto\nframe_time_s: 0.01\n"),
                            "graph.yaml", sets, diag);
  REQUIRE(s);
  CHECK(diag.all().empty());
  CHECK(s->shading == Shading::flat);
  CHECK(s->tessellation_auto);
  CHECK(s->frame_time_s == 0.01);
  for (const Object& o : s->objects) CHECK(o.spin_deg_per_s == 30);
  CHECK(first_error(read("scene:\n  preset: ee267\n", {{"spinn", YAML::Node(3), {"--set scene.spinn=3", 0, 0}}})) ==
        "--set scene.spinn=3: error: unknown scene key 'spinn' (did you mean 'spin'?); expected one of: preset, "
        "shading, tessellation, spin, frame_time_s, shading_cost, backdrop");
  const SceneOverride zero{"tessellation", YAML::Node(0), {"--set scene.tessellation=0", 0, 0}};
  CHECK(first_error(read("scene:\n  preset: ee267\n", {zero})) ==
        "--set scene.tessellation=0: error: scene tessellation must be a whole number from 1 to 64 or 'auto', got '0'");
}

TEST_CASE("object_model spins by spin times frame times frame time about the axis") {
  Object o;
  o.position = {10, 20, 30};
  o.scale = 2;
  o.spin_deg_per_s = 90;
  const double th = 90 * 30 / 60.0 * pi / 180;  // frame 30 at 1/60 s: 45 degrees
  const glm::dvec3 q{1, 2, 3};
  glm::dvec3 got = glm::dvec3(object_model(o, 30, 1 / 60.0) * glm::dvec4(q, 1));
  // Rotation about +y: x' = x·cos + z·sin, z' = −x·sin + z·cos.
  glm::dvec3 want = o.position + 2.0 * glm::dvec3(q.x * std::cos(th) + q.z * std::sin(th), q.y,
                                                  -q.x * std::sin(th) + q.z * std::cos(th));
  CHECK(glm::length(got - want) < 1e-12);
  o.spin_axis = {1, 1, 0};  // not unit: normalised. Rodrigues: v·cos + (k×v)·sin + k·(k·v)·(1 − cos)
  const glm::dvec3 k = glm::normalize(o.spin_axis);
  got = glm::dvec3(object_model(o, 30, 1 / 60.0) * glm::dvec4(q, 1));
  want = o.position +
         2.0 * (q * std::cos(th) + glm::cross(k, q) * std::sin(th) + k * glm::dot(k, q) * (1 - std::cos(th)));
  CHECK(glm::length(got - want) < 1e-12);
  CHECK(glm::dvec3(object_model(o, 0, 1 / 60.0) * glm::dvec4(q, 1)) == o.position + 2.0 * q);
}

TEST_CASE("a layer's tessellation is the level over its sampling factor, rounded, at least 1") {
  CHECK(layer_tessellation(16, 1.0) == 16);
  CHECK(layer_tessellation(16, 2.23) == 7);   // 7.17
  CHECK(layer_tessellation(16, 4.80) == 3);   // 3.33
  CHECK(layer_tessellation(16, 3.2) == 5);    // 5.0 exactly
  CHECK(layer_tessellation(8, 4.0) == 2);
  CHECK(layer_tessellation(3, 100.0) == 1);   // never below 1
  CHECK(layer_tessellation(16, 0.5) == 16);   // a factor below 1 (never planned) keeps the level
}

TEST_CASE("auto tessellation keeps patch edges near the target size in pixels") {
  // r 40 mm at 500 mm with f 1000 px: D = 2·40·1000/500 = 160 px, a patch 40 px, 40/4 = 10 exactly.
  CHECK(auto_tessellation(40, 500, 1000) == 10);
  CHECK(auto_tessellation(40, 499, 1000) == 11);           // 10.02 rounds up
  CHECK(auto_tessellation(40, 500, 1000, 8) == 5);
  CHECK(auto_tessellation(1, 100000, 1000) == 1);          // far away: at least 1
  CHECK(auto_tessellation(40, 50, 2000) == 64);            // close: at most 64
  CHECK(auto_tessellation(40, 30, 1000) == 64);            // the eye inside the bounding sphere
}

namespace {

// A mesh of quads given in framebuffer pixels of an 8 x 8 image, drawn with the identity matrix (w = 1), so NDC
// is x_fb/4 − 1; every value here is exact in binary. Each quad is two triangles split along a→c.
Mesh quads_px(const std::vector<std::array<glm::dvec3, 4>>& quads) {
  Mesh m;
  for (const auto& q : quads) {
    const uint32_t base = uint32_t(m.positions.size());
    for (const glm::dvec3& p : q) m.positions.push_back(glm::vec3(p.x / 4 - 1, p.y / 4 - 1, p.z));
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
  return m;
}

std::vector<bool> rectangle_px(int x0, int y0, int x1, int y1) {  // pixels x0 <= x < x1, y0 <= y < y1 of 8 x 8
  std::vector<bool> r(64, false);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) r[size_t(y * 8 + x)] = true;
  return r;
}

}  // namespace

TEST_CASE("the CPU rasterizer covers exactly the pixels whose centres a square contains") {
  // Edges between pixel centres: x 2..6, y 1..4 covers columns 2..5 and rows 1..3.
  const auto a =
      test::rasterize(quads_px({{{{2, 1, 0.5}, {6, 1, 0.5}, {6, 4, 0.5}, {2, 4, 0.5}}}}), glm::dmat4(1), 8, 8);
  CHECK(a.covered == rectangle_px(2, 1, 6, 4));
  // Edges through pixel centres: the top and left edges take their samples, the bottom and right ones do not.
  const auto b = test::rasterize(quads_px({{{{2.5, 1.5, 0.5}, {6.5, 1.5, 0.5}, {6.5, 4.5, 0.5}, {2.5, 4.5, 0.5}}}}),
                                 glm::dmat4(1), 8, 8);
  CHECK(b.covered == rectangle_px(2, 1, 6, 4));
  CHECK(test::intersection_over_union(a.covered, b.covered) == 1.0);
  CHECK(b.depth[b.at(3, 2)] == 0.5);
  CHECK(std::isinf(b.depth[b.at(0, 0)]));
  CHECK(b.triangle[b.at(0, 0)] == -1);
}

TEST_CASE("the top-left rule gives the samples on a shared edge to exactly one triangle") {
  // The diagonal from (0.5, 0.5) to (7.5, 7.5) passes through eight pixel centres.
  for (bool flip : {false, true}) {  // both windings
    Mesh m = quads_px({{{{0.5, 0.5, 0.5}, {7.5, 0.5, 0.5}, {7.5, 7.5, 0.5}, {0.5, 7.5, 0.5}}}});
    if (flip) std::swap(m.indices[1], m.indices[2]), std::swap(m.indices[4], m.indices[5]);
    Mesh upper = m, lower = m;
    upper.indices.resize(3);
    lower.indices.erase(lower.indices.begin(), lower.indices.begin() + 3);
    const auto u = test::rasterize(upper, glm::dmat4(1), 8, 8), l = test::rasterize(lower, glm::dmat4(1), 8, 8);
    int both = 0, diagonal_upper = 0;
    for (size_t k = 0; k < 64; ++k) both += u.covered[k] && l.covered[k];
    for (int d = 0; d < 8; ++d) diagonal_upper += u.covered[size_t(d * 8 + d)];
    CHECK(both == 0);
    // Upper-right triangle: its diagonal is a left edge (runs downward with the interior to its right), so it
    // takes the diagonal samples of rows 0..6; row 7 lies on the bottom edge y = 7.5 and belongs to neither.
    CHECK(diagonal_upper == 7);
    std::vector<bool> either(64);
    for (size_t k = 0; k < 64; ++k) either[k] = u.covered[k] || l.covered[k];
    CHECK(either == rectangle_px(0, 0, 7, 7));  // the square's right column x = 7 and bottom row y = 7 excluded
  }
}

TEST_CASE("the CPU rasterizer keeps the nearest fragment under either depth compare") {
  const Mesh m = quads_px({{{{0, 0, 0.25}, {8, 0, 0.25}, {8, 8, 0.25}, {0, 8, 0.25}}},
                           {{{0, 0, 0.75}, {4, 0, 0.75}, {4, 8, 0.75}, {0, 8, 0.75}}}});
  const auto less = test::rasterize(m, glm::dmat4(1), 8, 8, test::DepthCompare::less);
  const auto greater = test::rasterize(m, glm::dmat4(1), 8, 8, test::DepthCompare::greater);
  CHECK(less.depth[less.at(1, 1)] == 0.25);
  CHECK(less.triangle[less.at(1, 6)] < 2);
  CHECK(greater.depth[greater.at(1, 1)] == 0.75);
  CHECK(greater.triangle[greater.at(1, 6)] >= 2);
  CHECK(greater.depth[greater.at(6, 1)] == 0.25);  // only the first square reaches x = 6
  const auto clipped = test::rasterize(quads_px({{{{0, 0, 1.5}, {8, 0, 1.5}, {8, 8, 1.5}, {0, 8, 1.5}}}}),
                                       glm::dmat4(1), 8, 8);
  CHECK(std::none_of(clipped.covered.begin(), clipped.covered.end(), [](bool c) { return c; }));  // beyond far
}

TEST_CASE("the CPU rasterizer interpolates attributes perspective-correctly") {
  // A slanted triangle in view space; its interpolated view-space position must lie on each pixel's ray.
  Mesh m;
  m.positions = {{-40, -30, -100}, {50, -20, -300}, {0, 40, -150}};
  m.normals.assign(3, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2};
  const int w = 64, h = 48;
  const double fy = 1 / std::tan(40 * pi / 360);
  const auto img = test::rasterize(m, vulkan_perspective(40, double(w) / h, 10, 1000), w, h, test::DepthCompare::less,
                                   m.positions);
  int covered = 0;
  double worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!img.covered[img.at(x, y)]) continue;
      ++covered;
      const glm::dvec3 p = img.attribute[img.at(x, y)];
      const double ndc_x = 2 * (x + 0.5) / w - 1, ndc_y = 2 * (y + 0.5) / h - 1;
      // The ray through the pixel centre: x_v/−z_v = ndc_x·aspect/fy, y_v/−z_v = −ndc_y/fy (y down).
      worst = std::max({worst, std::abs(p.x / -p.z - ndc_x * (double(w) / h) / fy), std::abs(p.y / -p.z + ndc_y / fy)});
    }
  CHECK(covered > 200);
  CHECK(worst < 1e-9);
}

TEST_CASE("intersection over union counts shared over either") {
  const std::vector<bool> a{true, true, false, false}, b{false, true, true, false};
  CHECK(test::intersection_over_union(a, b) == Approx(1.0 / 3));
  CHECK(test::intersection_over_union({false, false}, {false, false}) == 1.0);
}
