// Rotational timewarp in the distort pass (docs/hmdview.md): a frame rendered at pose A and timewarped to pose B
// against a frame rendered at B, inside the central 60% of each eye's field, for all three methods; and the late
// pose read just before the distortion (FrameInputs::late_head) is the one used.
#include <catch2/catch.hpp>

#include <cmath>

#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "passes/builtin.hpp"

using namespace vrg;

namespace {

std::string headset_graph(const std::string& method) {
  return "vrgraph: 1\ndisplay: rift_cv1\nscene: {preset: ee267, backdrop: true, tessellation: 8}\n"
         "passes:\n"
         "  - {name: l, type: raster, out: {color: le}, params: {eye: left, target: distortion}}\n"
         "  - {name: r, type: raster, out: {color: re}, params: {eye: right, target: distortion}}\n"
         "  - {name: panel, type: distort, in: {left: le, right: re}, out: {dst: panel}, params: {target: distortion, "
         "timewarp: true, method: " + method + "}}\noutputs: [panel]\n";
}

// Mean absolute difference over the central 60% (by width and height) of each eye's half of the panel.
double central_error(const io::ImageF& a, const io::ImageF& b) {
  double sum = 0;
  size_t n = 0;
  const uint32_t half = a.width / 2;
  for (uint32_t e = 0; e < 2; ++e)
    for (uint32_t y = uint32_t(0.2 * a.height); y < uint32_t(0.8 * a.height); ++y)
      for (uint32_t x = uint32_t(0.2 * half); x < uint32_t(0.8 * half); ++x)
        for (int c = 0; c < 3; ++c, ++n) sum += std::fabs(a.at(e * half + x, y, c) - b.at(e * half + x, y, c));
  return sum / double(n);
}

}  // namespace

TEST_CASE("timewarp to pose B matches a frame rendered at B far better than the unwarped frame") {
  const optics::HeadPose a{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(0, 0, 0)};
  const optics::HeadPose b{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(3, 1, 0)};
  for (const std::string method : {"analytic", "lut", "mesh"}) {
    Diagnostics d;
    auto plan = graph::compile_graph_text(headset_graph(method), "tw.yaml", {"display.resolution=[432,240]"},
                                          passes::builtin_registry(), d, {},
                                          [](graph::CompileOptions& o) { o.readback_every_frame = true; });
    INFO(d.format());
    REQUIRE(plan);
    gpu::Context& ctx = test::test_context();
    const int errors_before = ctx.validation_errors();
    graph::Executor ex(ctx, *plan, {1});
    ex.upload_inputs({});
    auto frame = [&](long long f, const optics::HeadPose& render, std::optional<optics::HeadPose> display, bool late) {
      graph::FrameInputs in;
      in.frame = f;
      in.head = render;
      if (late) in.late_head = [display] { return display; };
      else in.display_head = display;
      ex.run_frame(in);
      return ex.read_output("panel");
    };
    const io::ImageF at_b = frame(0, b, std::nullopt, false);
    const io::ImageF warped = frame(1, a, b, false);
    const io::ImageF unwarped = frame(2, a, std::nullopt, false);
    const io::ImageF late = frame(3, a, b, true);
    const double with = central_error(warped, at_b), without = central_error(unwarped, at_b);
    INFO(method << ": mean abs error in the central 60%: " << with << " timewarped, " << without << " without");
    // What is left: the eyes' translation as the head turns about its centre (parallax, not corrected), the
    // changed specular highlights, and the resampling of the rendered image.
    CHECK(with < 0.1 * without);
    CHECK(with < 0.003);
    CHECK(late.data == warped.data);  // the late pose is the one the distortion used
    CHECK(ctx.validation_errors() == errors_before);
    WARN(method << ": rendered at A, shown at B (3 deg yaw, 1 deg pitch): mean abs error in the central 60% "
                << with << " timewarped, " << without << " without");
  }
}

TEST_CASE("a frame split for its late step keeps every step's timestamps, and a late first step does not wait") {
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  {
    // The eyes first, then the late distortion in a segment of its own: each segment resets only its queries.
    Diagnostics d;
    auto plan = graph::compile_graph_text(headset_graph("analytic"), "tw.yaml", {"display.resolution=[216,120]"},
                                          passes::builtin_registry(), d);
    INFO(d.format());
    REQUIRE(plan);
    graph::ExecutorOptions o;
    o.step_timing = graph::StepTiming::timestamps;
    graph::Executor ex(ctx, *plan, o);
    ex.upload_inputs({});
    std::vector<graph::CompletedFrame> done;
    for (int f = 0; f < 4; ++f) {
      graph::FrameInputs in;
      in.frame = f;
      in.late_head = [] { return std::optional<optics::HeadPose>(optics::HeadPose{}); };
      for (auto& c : ex.submit(in)) done.push_back(std::move(c));
    }
    for (auto& c : ex.finish()) done.push_back(std::move(c));
    REQUIRE(done.size() == 4);
    // Every step has its time: its own begin and end stamps, neither reset by the other segment.
    for (const auto& c : done) {
      REQUIRE(c.timing.step_ms.size() == plan->steps.size());
      for (double ms : c.timing.step_ms) CHECK(ms > 0);
    }
  }
  {
    // Only the distortion, of two input images: its first step is the late one.
    const std::string g = "vrgraph: 1\ndisplay: rift_cv1\ninputs: [l, r]\npasses:\n"
                          "  - {name: panel, type: distort, in: {left: l, right: r}, out: {dst: panel}, "
                          "params: {timewarp: true}}\noutputs: [panel]\n";
    Diagnostics d;
    const io::ImageF eye = test::random_image(108, 120, 4, 3);
    auto plan = graph::compile_graph_text(g, "late.yaml", {"display.resolution=[216,120]"}, passes::builtin_registry(), d,
                                          {{"l", eye.extent()}, {"r", eye.extent()}});
    INFO(d.format());
    REQUIRE(plan);
    graph::ExecutorOptions o;
    o.step_timing = graph::StepTiming::none;
    graph::Executor ex(ctx, *plan, o);
    ex.upload_inputs({{"l", eye}, {"r", eye}});
    graph::FrameInputs in;
    in.late_head = [] { return std::optional<optics::HeadPose>(optics::HeadPose{}); };
    ex.run_frame(in);
  }
  CHECK(ctx.validation_errors() == errors_before);
}
