// Live frames on lavapipe with validation (docs/live.md): a compiled graph run for many frames with a moving head
// and gaze creates nothing after its first frame; a head turn moves the image as the closed-form projection says;
// culling is decided per frame; frames in flight and re-recording change no pixel.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../support/reference.hpp"
#include "gpu_fixture.hpp"
#include "graph/compiler.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "graph/frame_source.hpp"
#include "optics/stereo.hpp"
#include "passes/builtin.hpp"
#include "passes/raster/camera.hpp"
#include "scene/scene.hpp"

using namespace vrg;

namespace {

std::string read_config_graph(const std::string& name) {
  std::ifstream in(std::string(VRGRAPH_SOURCE_DIR) + "/configs/graphs/" + name);
  REQUIRE(in);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

graph::Plan compile(const std::string& yaml, const std::vector<std::string>& sets,
                    const std::function<void(graph::CompileOptions&)>& adjust = {}) {
  Diagnostics d;
  auto plan = graph::compile_graph_text(yaml, "live.yaml", sets, passes::builtin_registry(), d, {}, adjust);
  INFO(d.format());
  REQUIRE(plan);
  return std::move(*plan);
}

// A gaze that circles the image centre once per second (both eyes).
std::string circling_gaze_csv() {
  std::string csv = "t_s,u,v\n";
  for (int i = 0; i <= 40; ++i) {
    const double t = i / 40.0, a = 2 * M_PI * t;
    csv += std::to_string(t * 20) + "," + std::to_string(0.5 + 0.3 * std::cos(a)) + "," +
           std::to_string(0.5 + 0.3 * std::sin(a)) + "\n";
  }
  return csv;
}

// Runs `frames` frames from `source` and checks that nothing is created after the first completed frame.
void run_without_creating(const graph::Plan& plan, const std::function<graph::FrameInputs(long long)>& inputs,
                          int frames) {
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  graph::ExecutorOptions live;  // the way a display loop runs it: two frames in flight, no per-step timing
  live.frames_in_flight = 2;
  live.step_timing = graph::StepTiming::none;
  graph::Executor ex(ctx, plan, live);
  ex.upload_inputs({});
  ex.run_frame(inputs(0));
  const gpu::CreationCounts after_first = ctx.creation_counts();
  int completed = 1;
  for (int f = 1; f < frames; ++f) completed += int(ex.submit(inputs(f)).size());
  completed += int(ex.finish().size());
  CHECK(completed == frames);
  const gpu::CreationCounts now = ctx.creation_counts();
  CHECK(now.memory_allocations == after_first.memory_allocations);
  CHECK(now.pipelines == after_first.pipelines);
  CHECK(now.descriptor_sets == after_first.descriptor_sets);
  CHECK(now.command_buffers == after_first.command_buffers);
  CHECK(ctx.validation_errors() == errors_before);
}

// Centroid (x, y) of the pixels with any light, and their count.
glm::dvec3 centroid(const io::ImageF& img) {
  glm::dvec3 c(0.0);
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x)
      if (img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2) > 0) c += glm::dvec3(x + 0.5, y + 0.5, 1);
  return c.z > 0 ? glm::dvec3(c.x / c.z, c.y / c.z, c.z) : c;
}

}  // namespace

TEST_CASE("the headset graph runs 1000 frames with a turning head and a moving gaze and creates nothing after frame 0") {
  const std::string dir = test::temp_dir("live_headset");
  const std::string gaze = dir + "/gaze.csv";
  std::ofstream(gaze) << circling_gaze_csv();
  const graph::Plan plan = compile(read_config_graph("headset_layered.yaml"),
                                   {"display.resolution=[216,120]", "scene.tessellation=auto"});
  graph::FrameSourceOptions o;
  o.motion = "yaw:90";
  o.gaze_path = gaze;
  const graph::FrameSource source(o);
  run_without_creating(plan, [&](long long f) { return source.frame(f); }, 1000);
}

TEST_CASE("the anaglyph graph runs 1000 frames with a turning head and creates nothing after frame 0") {
  const graph::Plan plan = compile(read_config_graph("anaglyph.yaml"), {"display.resolution=[192,108]"});
  graph::FrameSourceOptions o;
  o.motion = "yaw:90";
  const graph::FrameSource source(o);
  run_without_creating(plan, [&](long long f) { return source.frame(f); }, 1000);
}

TEST_CASE("a head turn moves each eye's image as the closed-form projection says and keeps the eyes on one row") {
  // Both eyes' color and linear view depth; the head turns 4 degrees left between the two frames.
  const std::string g = "vrgraph: 1\ndisplay: monitor_27in_1080p_800mm\nscene: {preset: ee267, tessellation: 12}\n"
                        "passes:\n"
                        "  - {name: l, type: raster, out: {color: lc, view_depth: lz}, params: {eye: left}}\n"
                        "  - {name: r, type: raster, out: {color: rc, view_depth: rz}, params: {eye: right}}\n"
                        "outputs: [lc, lz, rc, rz]\n";
  const std::vector<std::string> sets{"display.resolution=[480,270]"};
  const graph::Plan plan = compile(g, sets, [](graph::CompileOptions& o) { o.readback_every_frame = true; });
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  graph::Executor ex(ctx, plan);
  ex.upload_inputs({});
  const optics::HeadPose turned{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(4, 0, 0)};
  graph::FrameInputs a, b;
  b.frame = 1;
  b.head = turned;
  std::vector<graph::CompletedFrame> done = ex.submit(a);
  for (auto& f : ex.submit(b)) done.push_back(std::move(f));
  for (auto& f : ex.finish()) done.push_back(std::move(f));
  REQUIRE(done.size() == 2);
  CHECK(ctx.validation_errors() == errors_before);

  // The expected image at B: every lit pixel of A unprojected with its view depth and projected through B's eye,
  // both with the pass's own camera model in double precision (passes/raster/camera.hpp).
  const scene::Scene scene = *plan.scene;
  double row[2] = {0, 0};
  for (int e = 0; e < 2; ++e) {
    const std::string c = e == 0 ? "lc" : "rc", z = e == 0 ? "lz" : "rz";
    const optics::Eye eye = e == 0 ? optics::Eye::left : optics::Eye::right;
    const passes::EyeCamera cam_a =
        passes::eye_camera(scene, *plan.display_profile, eye, optics::DepthMode::reversed);
    const passes::EyeCamera cam_b = passes::with_head_pose(cam_a, turned);
    const io::ImageF &ca = done[0].outputs.at(c), &za = done[0].outputs.at(z), &cb = done[1].outputs.at(c);
    const optics::Frustum& f = cam_a.frustum;
    const glm::dmat4 a_to_b = cam_b.view * glm::inverse(cam_a.view);
    // Where a point of A's image (pixel coordinates, at view depth z) lands in B's.
    auto map = [&](double px, double py, double depth) {
      const double tx = (f.left + (f.right - f.left) * px / ca.width) / f.near;
      const double ty = (f.top - (f.top - f.bottom) * py / ca.height) / f.near;
      const glm::dvec4 p = a_to_b * glm::dvec4(tx * depth, ty * depth, -depth, 1);
      return glm::dvec2(((-p.x / p.z) * f.near - f.left) / (f.right - f.left) * ca.width,
                        (f.top - (-p.y / p.z) * f.near) / (f.top - f.bottom) * ca.height);
    };
    glm::dvec3 expected(0.0);
    for (uint32_t y = 0; y < ca.height; ++y)
      for (uint32_t x = 0; x < ca.width; ++x) {
        if (ca.at(x, y, 0) + ca.at(x, y, 1) + ca.at(x, y, 2) <= 0) continue;
        const double depth = za.at(x, y, 0), px = x + 0.5, py = y + 0.5;
        // Each pixel weighs the area it covers in B (the mapping's Jacobian): turning magnifies one side.
        const glm::dvec2 c = map(px, py, depth), dx = map(px + 0.5, py, depth) - map(px - 0.5, py, depth),
                         dy = map(px, py + 0.5, depth) - map(px, py - 0.5, depth);
        const double area = std::abs(dx.x * dy.y - dx.y * dy.x);
        expected += glm::dvec3(c * area, area);
      }
    expected /= expected.z;
    const glm::dvec3 before = centroid(ca), after = centroid(cb);
    INFO("eye " << e << ": centroid moved " << after.x - before.x << ", " << after.y - before.y
                << " px; the projection says " << expected.x - before.x << ", " << expected.y - before.y);
    CHECK(after.x - before.x > 30);  // turned left: the scene moves right
    CHECK(std::abs(after.x - expected.x) < 0.25);
    CHECK(std::abs(after.y - expected.y) < 0.25);
    row[e] = after.y;
  }
  CHECK(std::abs(row[0] - row[1]) < 0.25);
}

TEST_CASE("an object outside the frustum is culled and drawn from the frame it comes into view") {
  // Frame 0 looks 70 degrees to the left of the teapots; the head then turns back to them.
  const std::string g = "vrgraph: 1\ndisplay: monitor_27in_1080p_800mm\nscene: {preset: ee267, tessellation: 4}\n"
                        "passes:\n  - {name: eye, type: raster, out: {color: c}}\noutputs: [c]\n";
  const graph::Plan plan = compile(g, {"display.resolution=[192,108]"},
                                   [](graph::CompileOptions& o) { o.readback_every_frame = true; });
  gpu::Context& ctx = test::test_context();
  graph::Executor ex(ctx, plan, {1});
  ex.upload_inputs({});
  std::vector<double> drawn, lit;
  for (int f = 0; f <= 7; ++f) {
    graph::FrameInputs in;
    in.frame = f;
    in.head = optics::HeadPose{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(70 - 10 * f, 0, 0)};
    const graph::FrameTiming t = ex.run_frame(in);
    (void)t;
    drawn.push_back(ex.pass_counters(0).at(0).second);
    lit.push_back(centroid(ex.read_output("c")).z);
  }
  INFO("objects drawn per frame: " << drawn[0] << " " << drawn[2] << " " << drawn[4] << " " << drawn[7]);
  CHECK(drawn.front() == 0);  // all four teapots outside the frustum: none drawn
  CHECK(lit.front() == 0);
  CHECK(drawn.back() == 4);  // facing them again: all drawn
  CHECK(lit.back() > 200);
  for (size_t f = 1; f < drawn.size(); ++f) CHECK(drawn[f] >= drawn[f - 1]);  // each stays drawn once in view
}

TEST_CASE("frames in flight and re-recording every frame change no pixel of a moving sequence") {
  const std::string g = read_config_graph("headset_layered.yaml");
  const graph::Plan plan = compile(g, {"display.resolution=[216,120]", "scene.tessellation=4"},
                                   [](graph::CompileOptions& o) { o.readback_every_frame = true; });
  graph::FrameSourceOptions o;
  o.motion = "shake:20:0.5";
  const graph::FrameSource source(o);
  auto run = [&](int in_flight, graph::Recording recording) {
    graph::ExecutorOptions eo;
    eo.frames_in_flight = in_flight;
    eo.recording = recording;
    eo.step_timing = graph::StepTiming::none;
    graph::Executor ex(test::test_context(), plan, eo);
    ex.upload_inputs({});
    std::map<long long, io::ImageF> frames;
    for (int f = 0; f < 8; ++f)
      for (auto& done : ex.submit(source.frame(f))) frames[done.timing.frame] = done.outputs.at("panel");
    for (auto& done : ex.finish()) frames[done.timing.frame] = done.outputs.at("panel");
    return frames;
  };
  const int errors_before = test::test_context().validation_errors();
  const auto serial = run(1, graph::Recording::every_frame);
  const auto two = run(2, graph::Recording::when_changed);
  const auto three = run(3, graph::Recording::when_changed);
  REQUIRE(serial.size() == 8);
  for (long long f = 0; f < 8; ++f) {
    CHECK(serial.at(f).data == two.at(f).data);
    CHECK(serial.at(f).data == three.at(f).data);
  }
  CHECK(serial.at(0).data != serial.at(4).data);  // the head did move
  CHECK(test::test_context().validation_errors() == errors_before);
}

TEST_CASE("the fovea follows the gaze across the image and stays the full-resolution render bit for bit") {
  const double blend = 6;
  const std::string g = "vrgraph: 1\ndisplay: guenter_1080p_590mm\nscene: {preset: ee267, tessellation: 8, backdrop: true}\n"
                        "passes:\n  - {name: full, type: raster, out: {color: full}}\n"
                        "  - {name: fov, type: foveated_raster, out: {dst: fov}, params: {m: 0.05, layers: 3, s2: 2, "
                        "s3: 4, blend_px: " + std::to_string(blend) + "}}\noutputs: [full, fov]\n";
  const graph::Plan plan = compile(g, {"display.resolution=[480,270]"},
                                   [](graph::CompileOptions& o) { o.readback_every_frame = true; });
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  graph::Executor ex(ctx, plan, {1});
  ex.upload_inputs({});
  const int fov_pass = plan.find_pass("fov");
  const auto& profile = *plan.display_profile;
  // The fovea's half-size from the acuity model in closed form: e1 = (s2·ω* − ω0)/m, r = d·tan(e1)/p.
  const double pitch = profile.width_mm / 480, distance = profile.viewer_distance_mm;
  const double w_star = 2 * 2 * std::atan(pitch / (2 * distance)) * 180 / M_PI;
  const double e1 = (2 * w_star - 1.0 / 48) / 0.05;
  const double r = distance * std::tan(e1 * M_PI / 180) / pitch;
  int frames_compared = 0;
  for (int f = 0; f < 9; ++f) {
    graph::FrameInputs in;
    in.frame = f;
    const glm::dvec2 gaze{0.1 + 0.1 * f, 0.2 + 0.075 * f};  // from the upper left towards the lower right
    in.gaze = {gaze, gaze};
    ex.run_frame(in);
    std::map<std::string, double> c;
    for (const auto& [k, v] : ex.pass_counters(fov_pass)) c[k] = v;
    const double gx = gaze.x * 480, gy = gaze.y * 270;
    const int x0 = int(c["layer0 x0"]), x1 = int(c["layer0 x1"]), y0 = int(c["layer0 y0"]), y1 = int(c["layer0 y1"]);
    INFO("frame " << f << ": gaze (" << gx << ", " << gy << "), fovea [" << x0 << ", " << x1 << ") x [" << y0 << ", "
                  << y1 << "), r = " << r);
    // The square: [gaze - r, gaze + r] rounded outward and clipped to the image.
    CHECK(x0 == std::max(0, int(std::floor(gx - r))));
    CHECK(x1 == std::min(480, int(std::ceil(gx + r))));
    CHECK(y0 == std::max(0, int(std::floor(gy - r))));
    CHECK(y1 == std::min(270, int(std::ceil(gy + r))));
    const io::ImageF full = ex.read_output("full"), fov = ex.read_output("fov");
    size_t compared = 0, different = 0;
    // Inside the blend band (edges on the image border are not blended).
    const int bx0 = x0 > 0 ? x0 + int(blend) + 1 : 0, bx1 = x1 < 480 ? x1 - int(blend) - 1 : 480;
    const int by0 = y0 > 0 ? y0 + int(blend) + 1 : 0, by1 = y1 < 270 ? y1 - int(blend) - 1 : 270;
    for (int y = by0; y < by1; ++y)
      for (int x = bx0; x < bx1; ++x)
        for (int k = 0; k < 4; ++k) {
          ++compared;
          different += full.at(uint32_t(x), uint32_t(y), k) != fov.at(uint32_t(x), uint32_t(y), k);
        }
    CHECK(compared > 2000);
    CHECK(different == 0);
    frames_compared += compared > 0;
  }
  CHECK(frames_compared == 9);
  CHECK(ctx.validation_errors() == errors_before);
}

TEST_CASE("dof reading the layers follows a moving gaze: every frame matches the composited graph's") {
  // The layer squares move with the gaze, so dof's block lists and its color resolve are sorted again and its
  // frame slots recorded again; with two frames in flight each slot keeps its own squares. Every frame of the
  // headset graph with depth of field, reading the layers, must match the same frame with the composites: within the
  // composite's own rounding in its blend bands (2 rgba16f steps), identical in most values.
  const std::string g = read_config_graph("headset_dof.yaml");
  const std::vector<std::string> small{"display.resolution=[432,240]", "scene.tessellation=4", "left_dof.pupil_mm=8",
                                       "right_dof.pupil_mm=8"};
  std::vector<std::string> composited = small;
  composited.insert(composited.end(), {"left_dof.read_layers=false", "right_dof.read_layers=false"});
  auto run = [&](const std::vector<std::string>& sets) {
    const graph::Plan plan = compile(g, sets, [](graph::CompileOptions& o) { o.readback_every_frame = true; });
    graph::ExecutorOptions eo;
    eo.frames_in_flight = 2;
    eo.step_timing = graph::StepTiming::none;
    graph::Executor ex(test::test_context(), plan, eo);
    ex.upload_inputs({});
    std::map<long long, io::ImageF> frames;
    for (int f = 0; f < 6; ++f) {
      graph::FrameInputs in;
      in.frame = f;
      const glm::dvec2 gaze{0.2 + 0.12 * f, 0.7 - 0.08 * f};  // across the image, so the squares move every frame
      in.gaze = {gaze, gaze};
      for (auto& done : ex.submit(in)) frames[done.timing.frame] = done.outputs.at("panel");
    }
    for (auto& done : ex.finish()) frames[done.timing.frame] = done.outputs.at("panel");
    return frames;
  };
  const int errors_before = test::test_context().validation_errors();
  const auto direct = run(small), composite = run(composited);
  REQUIRE(direct.size() == 6);
  REQUIRE(composite.size() == 6);
  for (long long f = 0; f < 6; ++f) {
    const io::ImageF &a = direct.at(f), &b = composite.at(f);
    size_t differ = 0;
    double worst = 0;
    for (size_t i = 0; i < a.data.size(); ++i) {
      differ += a.data[i] != b.data[i];
      worst = std::max(worst, std::fabs(a.data[i] - b.data[i]) / test::half_ulp(b.data[i]));
    }
    INFO("frame " << f << ": " << differ << " of " << a.data.size() << " values differ, worst " << worst
                  << " rgba16f steps");
    CHECK(worst <= 2.0);
    CHECK(differ < a.data.size() / 50);
  }
  CHECK(direct.at(0).data != direct.at(5).data);  // the focus and the squares did move
  CHECK(test::test_context().validation_errors() == errors_before);
}
