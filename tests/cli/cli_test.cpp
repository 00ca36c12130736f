// vrgraph end to end: exit statuses, messages, outputs on disk (docs/design.md, command-line contract).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../support/reference.hpp"
#include "io/exr.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace vrg;
using namespace vrg::test;

TEST_CASE("run blurs an input EXR end to end matching the CPU reference") {
  const fs::path dir = temp_dir("run");
  io::ImageF in = io::ImageF::filled(32, 20, 4);
  for (uint32_t y = 0; y < 20; ++y)
    for (uint32_t x = 0; x < 32; ++x)
      for (int c = 0; c < 4; ++c) in.at(x, y, c) = float(((x * 7 + y * 3 + uint32_t(c)) % 16)) / 16.0f;
  io::write_exr((dir / "in.exr").string(), in);
  const Result r = vrgraph("run " + src("configs/graphs/blur.yaml") + " --input frame=" + (dir / "in.exr").string() +
                           " --output blurred=" + (dir / "out.exr").string() + " --timings");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("device: llvmpipe") != std::string::npos);
  CHECK(r.out.find("blur") != std::string::npos);
  const io::ImageF out = io::read_exr_rgba((dir / "out.exr").string());
  const auto ref = test::reference_gaussian(in, 3.0, 8);
  double ulps = 0;
  for (size_t i = 0; i < ref.size(); ++i) ulps = std::max(ulps, std::fabs(out.data[i] - ref[i]) / test::half_ulp(ref[i]));
  CHECK(ulps <= 1.0);
}

TEST_CASE("run writes every output to --out-dir as NAME.exr and PNG previews on request") {
  const fs::path dir = temp_dir("outdir");
  const Result r = vrgraph("run " + src("configs/graphs/demo.yaml") + " --out-dir " + (dir / "o").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(dir / "o" / "blurred.exr"));
  CHECK(fs::exists(dir / "o" / "preview.exr"));
  const Result p = vrgraph("run " + src("configs/graphs/demo.yaml") + " --output preview=" + (dir / "p.png").string());
  REQUIRE(p.status == 0);
  CHECK(fs::file_size(dir / "p.png") > 1000);
}

TEST_CASE("a failed output write exits 1 names the path and leaves no file behind") {
  const fs::path dir = temp_dir("fail");
  // /proc refuses new files even for root.
  const Result r = vrgraph("run " + src("configs/graphs/demo.yaml") + " --output blurred=/proc/vrgraph_out.exr");
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(r.out.find("/proc/vrgraph_out.exr") != std::string::npos);
  CHECK_FALSE(fs::exists("/proc/vrgraph_out.exr"));
  const Result m = vrgraph("run " + src("configs/graphs/demo.yaml") + " --output blurred=" +
                           (dir / "missing" / "x.exr").string());
  CHECK(m.status == 1);
  CHECK_FALSE(fs::exists(dir / "missing"));
}

TEST_CASE("check --json prints the schedule culled passes memory blocks and peak memory") {
  const fs::path dir = temp_dir("check");
  write_text(dir / "g.yaml", R"(vrgraph: 1
passes:
  - {name: p, type: pattern, out: {dst: a}, params: {size: [64, 64]}}
  - {name: b1, type: gaussian, in: {src: a}, out: {dst: b}}
  - {name: b2, type: gaussian, in: {src: b}, out: {dst: c}}
  - {name: unused, type: convert, in: {src: a}, out: {dst: d}}
outputs: [c]
)");
  const Result r = vrgraph("check " + (dir / "g.yaml").string() + " --json");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["schedule"].size() == 3);
  CHECK(j["schedule"][1]["name"] == "b1");
  CHECK(j["schedule"][1]["steps"].size() == 2);
  REQUIRE(j["culled"].size() == 1);
  CHECK(j["culled"][0]["name"] == "unused");
  CHECK(j["memory"]["peak_transient_bytes_unaliased"].get<uint64_t>() == 64 * 64 * (8 + 8 + 16 + 16));
  CHECK(j["memory"]["peak_transient_bytes_aliased"].get<uint64_t>() <
        j["memory"]["peak_transient_bytes_unaliased"].get<uint64_t>());
  bool has_block = false;
  for (const auto& res : j["resources"]) has_block = has_block || res["block"].is_number();
  CHECK(has_block);
}

TEST_CASE("a broken graph exits 2 with every error at its line and column") {
  const fs::path dir = temp_dir("broken");
  write_text(dir / "bad.yaml", "vrgraph: 1\npasses:\n  - {name: a, type: gausian, out: {dst: x}}\n"
                               "  - {name: b, type: pattern, out: {dst: y}, params: {sise: [4, 4]}}\noutputs: [x, y]\n");
  const Result r = vrgraph("check " + (dir / "bad.yaml").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("bad.yaml:3:21: error: unknown pass type 'gausian' (did you mean 'gaussian'?)") != std::string::npos);
  CHECK(r.out.find("bad.yaml:4:54: error: pass 'b' (pattern) has no parameter 'sise' (did you mean 'size'?)") !=
        std::string::npos);
  CHECK(r.out.find("vrgraph: 2 errors") != std::string::npos);
}

TEST_CASE("bad inputs and bad usage exit 2 with a message") {
  const fs::path dir = temp_dir("inputs");
  write_text(dir / "not.exr", "this is not an EXR file");
  const std::string blur = src("configs/graphs/blur.yaml");
  Result r = vrgraph("run " + blur + " --input frame=" + (dir / "none.exr").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("none.exr") != std::string::npos);
  r = vrgraph("run " + blur + " --input frame=" + (dir / "not.exr").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("not.exr") != std::string::npos);
  r = vrgraph("run " + blur);
  CHECK(r.status == 2);
  CHECK(r.out.find("input 'frame' is not bound") != std::string::npos);
  r = vrgraph("run " + blur + " --input fram=x.exr");
  CHECK(r.status == 2);
  CHECK(r.out.find("no input named 'fram' (did you mean 'frame'?)") != std::string::npos);
  r = vrgraph("run " + src("configs/graphs/demo.yaml") + " --output blured=x.exr");
  CHECK(r.status == 2);
  CHECK(r.out.find("did you mean 'blurred'?") != std::string::npos);
  r = vrgraph("run " + src("configs/graphs/demo.yaml") + " --output blurred=x.tiff");
  CHECK(r.status == 2);
  r = vrgraph("run " + src("configs/graphs/demo.yaml") + " --device banana");
  CHECK(r.status == 2);
  CHECK(r.out.find("banana") != std::string::npos);
  r = vrgraph("frobnicate");
  CHECK(r.status == 2);
  r = vrgraph("check " + src("configs/graphs/demo.yaml") + " --set blur.sigma=huge");
  CHECK(r.status == 2);
  CHECK(r.out.find("--set blur.sigma=huge: error: parameter 'sigma' of pass 'blur' must be a finite number") !=
        std::string::npos);
}

TEST_CASE("passes --json lists every pass type with its parameter schema") {
  const Result r = vrgraph("passes --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> types;
  for (const auto& t : j) types.push_back(t["type"]);
  CHECK(types == std::vector<std::string>{"pattern", "gaussian", "convert", "copy", "anaglyph", "raster", "foveated_raster", "foveate", "dof", "distort"});
  CHECK(j[1]["params"][0]["name"] == "sigma");
  CHECK(j[1]["params"][0]["unit"] == "px");
  CHECK(j[1]["params"][1]["default"] == "ceil(3·sigma)");
}

TEST_CASE("bench reports each pass and the same-run copy reference") {
  const Result r = vrgraph("bench " + src("configs/graphs/demo.yaml") + " --frames 2 --warmup 0 --json" +
                           " --set star.size=[128,64]");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  REQUIRE(j["passes"].size() == 3);
  CHECK(j["passes"][1]["pixels_written"] == 1920 * 1080);
  CHECK(j["copy_reference"]["median_ms"].get<double>() > 0);
}

TEST_CASE("bench prints each pass's floor: the fewest bytes it must read and write, as copies of the reference") {
  // No display: the reference copy is the largest output, 64x48 rgba16f (16 bytes a pixel read and written). Counted
  // by hand from what each pass must touch: the Gaussian reads rgba16f, writes and reads its rgba32f scratch and
  // writes rgba16f (8 + 16 + 16 + 8 = 48 bytes a pixel: 3 copies; its horizontal step 1.5), the anaglyph reads two
  // images and writes one (1.5), the copy is one, and a copy into rgba32f 1.5.
  const fs::path dir = temp_dir("bench_floor");
  write_text(dir / "g.yaml", "vrgraph: 1\nresources: {w: {format: rgba32f}}\npasses:\n"
                             "  - {name: a, type: pattern, out: {dst: a}, params: {size: [64, 48]}}\n"
                             "  - {name: b, type: gaussian, in: {src: a}, out: {dst: b}}\n"
                             "  - {name: m, type: anaglyph, in: {left: a, right: b}, out: {dst: m}}\n"
                             "  - {name: c, type: copy, in: {src: m}, out: {dst: c}}\n"
                             "  - {name: w, type: copy, in: {src: m}, out: {dst: w}}\n"
                             "outputs: [c, w]\n");
  const Result r = vrgraph("bench " + (dir / "g.yaml").string() + " --frames 1 --warmup 0 --json");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  REQUIRE(j["passes"].size() == 5);
  CHECK(!j["passes"][0].contains("floor_copies"));  // a pattern has no estimate
  CHECK(j["passes"][1]["floor_copies"].get<double>() == 3.0);
  CHECK(j["passes"][1]["steps"][0]["floor_copies"].get<double>() == 1.5);
  CHECK(j["passes"][2]["floor_copies"].get<double>() == 1.5);
  CHECK(j["passes"][3]["floor_copies"].get<double>() == 1.0);
  CHECK(j["passes"][4]["floor_copies"].get<double>() == 1.5);  // reads 8 bytes a pixel, writes 16
  const Result text = vrgraph("bench " + (dir / "g.yaml").string() + " --frames 1 --warmup 0");
  CHECK(text.out.find("x copy  floor") != std::string::npos);
}

TEST_CASE("bench's floor of the distortion and of the depth of field, counted by hand") {
  // The headset graph's reference copy is one eye's viewport. Each eye's distortion step writes that many panel
  // pixels (8 bytes) and reads three rgba16f texels for each (24 bytes): 32 of the copy's 16, 2 copies a step.
  Result r = vrgraph("bench " + src("configs/graphs/headset.yaml") +
                     " --set display.resolution=[216,120] --frames 1 --warmup 0 --frames-in-flight 1 --json");
  INFO(r.out);
  REQUIRE(r.status == 0);
  auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  const nlohmann::json* panel = nullptr;
  for (const auto& p : j["passes"])
    if (p["type"] == "distort") panel = &p;
  REQUIRE(panel);
  CHECK((*panel)["floor_copies"].get<double>() == 4.0);
  CHECK((*panel)["steps"][0]["floor_copies"].get<double>() == 2.0);
  // dof on an rgba16f color and a d32 depth of the display's size: the depth read (4 bytes) and the copy of the
  // color (8 + 8) are 20 of 16; with no pupil the shaders read no depth, 16 of 16.
  for (const auto& [pupil, want] : {std::pair{"4", 1.25}, std::pair{"0", 1.0}}) {
    r = vrgraph("bench " + src("configs/graphs/dof.yaml") + " --set display.resolution=[192,108] --set dof.pupil_mm=" +
                pupil + " --frames 1 --warmup 0 --frames-in-flight 1 --json");
    INFO(r.out);
    REQUIRE(r.status == 0);
    j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    CHECK(j["passes"][1]["type"] == "dof");
    CHECK(j["passes"][1]["floor_copies"].get<double>() == want);
  }
  // Reading layer sets (headset_dof.yaml: each eye's dof reads its color and view depth layers), the copy and the
  // tiles of dof count images that are never made: no estimate, where the composited graph has one.
  for (const std::string layers : {"true", "false"}) {
    r = vrgraph("bench " + src("configs/graphs/headset_dof.yaml") + " --set display.resolution=[216,120] --set "
                "left_dof.read_layers=" + layers + " --frames 1 --warmup 0 --frames-in-flight 1 --json");
    INFO(r.out);
    REQUIRE(r.status == 0);
    j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    const nlohmann::json* dof = nullptr;
    for (const auto& p : j["passes"])
      if (p["name"] == "left_dof") dof = &p;
    REQUIRE(dof);
    CHECK((*dof).contains("floor_copies") == (layers == "false"));
  }
}

TEST_CASE("docs/passes.md is what vrgraph passes --markdown prints") {
  const Result r = vrgraph("passes --markdown");
  REQUIRE(r.status == 0);
  std::ifstream in(src("docs/passes.md"));
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Regenerate with: vrgraph passes --markdown > docs/passes.md
  CHECK(doc == r.out);
}

TEST_CASE("optics prints what a headset profile implies and reports bad profiles with exit 2") {
  const Result r = vrgraph("optics rift_cv1 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  // Thin lens (docs/stereo.md): f = 40, d' = 38: M = f/(f - d') = 20, d = f·d'/(f - d') = 760 mm.
  CHECK(j.dump().find("760") != std::string::npos);
  CHECK(j["eye_resolution"][0] == 1080);
  CHECK(j["eyes"]["left"]["center_uv"][1].get<double>() == 0.5);
  Result bad = vrgraph("optics rift_cv2");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("unknown display profile 'rift_cv2' (did you mean 'rift_cv1'?)") != std::string::npos);
  bad = vrgraph("optics rift_cv1 --set lens_to_panel_mm=41");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("lens_to_panel_mm (41) must be less than focal_length_mm (40)") != std::string::npos);
  bad = vrgraph("optics rift_cv1 --set lens");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--set lens: error: expected --set display.KEY=VALUE (or KEY=VALUE)") != std::string::npos);
  // A profile whose distortion is not a mapping cannot have its fields set.
  const fs::path dir = temp_dir("optics");
  write_text(dir / "h.yaml", "kind: headset\nresolution: [1280, 800]\nwidth_mm: 149.76\nheight_mm: 93.6\nipd_mm: 64\n"
                             "lens_separation_mm: 63.5\nfocal_length_mm: 40\nlens_to_panel_mm: 39\neye_relief_mm: 12\n"
                             "distortion: 3\n");
  bad = vrgraph("optics " + (dir / "h.yaml").string() + " --set distortion.model=polynomial");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("cannot set distortion.model: the profile's 'distortion' is not a mapping") != std::string::npos);
}

TEST_CASE("a scene override on a graph without a scene is an error with exit 2") {
  const Result r = vrgraph("check " + src("configs/graphs/demo.yaml") + " --set scene.spin=1");
  CHECK(r.status == 2);
  CHECK(r.out.find("--set scene.spin=1: error: the graph has no 'scene:' section to override") != std::string::npos);
}

TEST_CASE("a raster pass without a scene and an unknown display are graph errors with exit 2") {
  const fs::path dir = temp_dir("raster");
  write_text(dir / "g.yaml", "vrgraph: 1\ndisplay: monitor_27in\npasses:\n  - {name: r, type: raster, out: {color: c}}\n"
                             "outputs: [c]\n");
  const Result r = vrgraph("check " + (dir / "g.yaml").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("g.yaml:2:10: error: unknown display profile 'monitor_27in'") != std::string::npos);
  CHECK(r.out.find("a raster pass needs a 'scene:' section") != std::string::npos);
}

TEST_CASE("the anaglyph demo renders both eyes and the merge with PNG previews") {
  const fs::path dir = temp_dir("demo");
  const Result r = vrgraph("run " + src("configs/graphs/anaglyph.yaml") + " --out-dir " + dir.string() +
                           " --preview --set left.size=[192,108] --set right.size=[192,108]");
  INFO(r.out);
  REQUIRE(r.status == 0);
  for (const char* f : {"anaglyph.exr", "anaglyph.png", "left_eye.exr", "left_eye.png", "right_eye.exr", "right_eye.png"})
    CHECK(fs::exists(dir / f));
  const io::ImageF a = io::read_exr_rgba((dir / "anaglyph.exr").string());
  CHECK(a.width == 192);
  double lit = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) lit += a.at(x, y, 0) > 0.05 ? 1 : 0;
  CHECK(lit > 100);  // the teapots are there
}

TEST_CASE("foveabench reports analytic savings from no foveation to collapsed inner layers") {
  const fs::path dir = temp_dir("fovea");
  const Result r = foveabench("--no-measure --m 0,0.0275,1000000 --csv " + (dir / "a.csv").string() + " --json " +
                              (dir / "a.json").string() + " --plot " + (dir / "a.svg").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "a.json"));
  REQUIRE(j["rows"].size() == 3);
  CHECK(j["rows"][0]["analytic_savings"].get<double>() == 1.0);  // m = 0: the fovea covers everything
  CHECK(j["rows"][0]["layers"].size() == 1);
  CHECK(j["rows"][1]["analytic_savings"].get<double>() > 1.0);
  CHECK(j["rows"][2]["layers"].size() == 1);  // a huge m leaves only the outer layer
  CHECK(j["rows"][2]["analytic_savings"].get<double>() > j["rows"][1]["analytic_savings"].get<double>());
  CHECK(fs::file_size(dir / "a.csv") > 100);
  std::ifstream svg(dir / "a.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  CHECK(text.find("<svg") == 0);
  CHECK(text.find("analytic pixel savings") != std::string::npos);
}

TEST_CASE("foveabench compares the post-process with its own plan, not the layered pass's") {
  // fov.* changes the foveated_raster pass alone: the foveate pass keeps its fovea, which it passes through exactly.
  const fs::path dir = temp_dir("fovea_post_plan");
  const Result r = foveabench("--m 0.05 --frames 1 --warmup 0 --set display.resolution=[384,216] --set fov.s2=3 "
                              "--set fov.s3=6 --json " + (dir / "m.json").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "m.json"));
  CHECK(j["rows"][0]["post_process"]["fovea_max_abs"].get<double>() == 0.0);
}

TEST_CASE("foveabench measures layered rendering against full resolution") {
  const fs::path dir = temp_dir("fovea_measure");
  const Result r = foveabench("--m 0.05 --frames 1 --warmup 0 --set display.resolution=[384,216] --json " +
                              (dir / "m.json").string() + " --csv " + (dir / "m.csv").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "m.json"));
  const auto& m = j["rows"][0]["measured"];
  CHECK(m["full_ms"].get<double>() > 0);
  CHECK(m["foveated_ms"].get<double>() > 0);
  // The layers alone: the frame less its composite.
  CHECK(m["layers_ms"].get<double>() > 0);
  CHECK(m["layers_ms"].get<double>() < m["foveated_ms"].get<double>());
  CHECK(m["fovea_max_abs"].get<double>() <= 1.0 / 1024);  // the fovea is the full-resolution render to rounding
  const auto& post = j["rows"][0]["post_process"];
  CHECK(post["ms"].get<double>() > 0);
  CHECK(post["fovea_max_abs"].get<double>() == 0.0);  // the post-process passes its input through in the fovea
  // Each layer's draw time, inner first, in the table and the CSV: one positive figure per layer of the plan.
  CHECK(r.out.find("layer draws ms") != std::string::npos);
  std::ifstream csv(dir / "m.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  CHECK(header.substr(header.rfind(',') + 1) == "layer_draw_ms");
  // Each layer's composite step, inner first, adds up to the composite's time.
  const auto& comp = m["composite_layer_ms"];
  REQUIRE(comp.size() == j["rows"][0]["layers"].size());
  double sum = 0;
  for (const auto& c : comp) sum += c.get<double>();
  CHECK(sum == Approx(m["composite_ms"].get<double>()).epsilon(1e-9));
  // The composite against a same-run copy of its output: of one frame, the one frame's ratio.
  CHECK(m["copy_ms"].get<double>() > 0);
  CHECK(m["composite_over_copy"].get<double>() ==
        Approx(m["composite_ms"].get<double>() / m["copy_ms"].get<double>()).epsilon(1e-9));
  CHECK(r.out.find("comp/copy") != std::string::npos);
  std::stringstream draws(row.substr(row.rfind(',') + 1));
  size_t n = 0;
  for (std::string ms; std::getline(draws, ms, '/'); ++n) CHECK(std::stod(ms) > 0);
  CHECK(n == j["rows"][0]["layers"].size());
}

TEST_CASE("foveabench --display-step reads the layers in the display step: no composite, the fovea unchanged") {
  const fs::path dir = temp_dir("fovea_display");
  const Result r = foveabench("--m 0.05 --frames 1 --warmup 0 --display-step --set display.resolution=[384,216] --json " +
                              (dir / "m.json").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "m.json"));
  const auto& m = j["rows"][0]["measured"];
  CHECK(m["composite_ms"].get<double>() == 0.0);  // the display step reads the layers: nothing composites them
  CHECK(m["composite_layer_ms"].empty());
  CHECK(m["copy_ms"].is_null());  // and nothing is compared with a copy
  CHECK(m["composite_over_copy"].is_null());
  const auto& shown = j["rows"][0]["display_step"];
  CHECK(shown["full_ms"].get<double>() > 0);
  CHECK(shown["layered_ms"].get<double>() > 0);
  CHECK(m["fovea_max_abs"].get<double>() == 0.0);  // the step's fovea pixels are the full render's, bit for bit
  CHECK(r.out.find("frame x") != std::string::npos);
}

TEST_CASE("foveabench --gaze-path measures each frame at its gaze and the fovea stays the full render") {
  const fs::path dir = temp_dir("fovea_gaze");
  // At 10 frames per second frame k is the path's row at t = 0.1·k (configs/motion/gaze_sweep.csv).
  const Result r = foveabench("--m 0.05 --gaze-path " + src("configs/motion/gaze_sweep.csv") +
                              " --fps 10 --frames 3 --warmup 0 --set display.resolution=[384,216] --csv " +
                              (dir / "g.csv").string() + " --plot " + (dir / "g.svg").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("fovea identical to the full render in 3 of 3 frames") != std::string::npos);
  std::ifstream csv(dir / "g.csv");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  REQUIRE(rows.size() == 4);
  CHECK(rows[0][2] == "u");
  const char* want[3][2] = {{"0.5000", "0.5000"}, {"0.5548", "0.5773"}, {"0.6082", "0.6469"}};
  for (size_t k = 1; k < 4; ++k) {
    CHECK(rows[k][2] == want[k - 1][0]);
    CHECK(rows[k][3] == want[k - 1][1]);
    CHECK(std::stod(rows[k][6]) > 0);    // a measured speedup
    CHECK(std::stod(rows[k][7]) > 1);    // analytic savings
    CHECK(std::stod(rows[k][8]) == 0.0); // the fovea, bit for bit
  }
  CHECK(fs::exists(dir / "g.svg"));
  Result bad = foveabench("--gaze-path " + src("configs/motion/gaze_sweep.csv"));
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--gaze-path measures one m: give --m M") != std::string::npos);
  bad = foveabench("--m 0.05 --gaze 10,10 --gaze-path " + src("configs/motion/gaze_sweep.csv"));
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--gaze and --gaze-path both set the gaze") != std::string::npos);
  bad = foveabench("--m 0.05 --gaze-path " + (dir / "missing.csv").string());
  CHECK(bad.status == 2);
  bad = foveabench("--m 0.05 --no-measure --gaze-path " + src("configs/motion/gaze_sweep.csv"));
  CHECK(bad.status == 2);
  CHECK(bad.out.find("cannot be used with --no-measure") != std::string::npos);
  bad = foveabench("--m 0.05 --json x.json --gaze-path " + src("configs/motion/gaze_sweep.csv"));
  CHECK(bad.status == 2);
  CHECK(bad.out.find("writes --csv and --plot, not --json") != std::string::npos);
  // Frame 0 looks at the centre, where the moved plan is the rest plan: its analytic savings are the planner's.
  const Result still = foveabench("--m 0.05 --no-measure --set display.resolution=[384,216] --json " +
                                  (dir / "still.json").string());
  REQUIRE(still.status == 0);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "still.json"));
  CHECK(std::fabs(std::stod(rows[1][7]) - j["rows"][0]["analytic_savings"].get<double>()) < 1e-4);
}

TEST_CASE("foveabench rejects bad arguments with exit 2") {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--m abc --no-measure", "--m abc: 'abc' is not a number"},
      {"--m -0.01 --no-measure", "m must be a finite number >= 0, got -0.01"},
      {"--m-range 0.05:0.01:0.01 --no-measure", "needs FIRST <= LAST and STEP > 0"},
      {"--m-range 0.01-0.05 --no-measure", "expected FIRST:LAST:STEP"},
      {"--m 0.02 --gaze 400 --no-measure", "--gaze 400: expected X,Y"},
  };
  for (const auto& c : cases) {
    const Result r = foveabench(c.args);
    INFO(c.args << "\n" << r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find(c.message) != std::string::npos);
  }
  CHECK(foveabench("--layers 9 --no-measure").status == 2);
  const Result r = foveabench("--display nowhere --no-measure --m 0.02");
  CHECK(r.status == 2);
  CHECK(r.out.find("unknown display profile 'nowhere'") != std::string::npos);
}

TEST_CASE("tradeoff measures settings against a reference and more spiral taps err less") {
  const fs::path dir = temp_dir("tradeoff");
  write_text(dir / "g.yaml", "vrgraph: 1\ndisplay: guenter_1080p_590mm\ninputs: {color: {channels: rgba, size: [64, 48]}, z: z}\npasses:\n"
                             "  - {name: d, type: dof, in: {color: color, depth: z}, out: {dst: out}, "
                             "params: {focus_mm: 600, pupil_mm: 4}}\noutputs: [out]\n");
  io::ImageF z = io::ImageF::filled(64, 48, 1, 1200.0f);
  for (uint32_t x = 0; x < 32; ++x)
    for (uint32_t y = 0; y < 48; ++y) z.at(x, y, 0) = 300.0f;
  io::write_exr((dir / "z.exr").string(), z);
  const Result r = vrgraph("tradeoff " + (dir / "g.yaml").string() + " --input z=" + (dir / "z.exr").string() +
                           " --pass d --reference samples=disc --setting samples=spiral,taps=4 --setting "
                           "samples=spiral,taps=64 --frames 1 --warmup 0 --csv " + (dir / "t.csv").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  std::ifstream csv(dir / "t.csv");
  std::string header, ref, few, many;
  std::getline(csv, header);
  std::getline(csv, ref);
  std::getline(csv, few);
  std::getline(csv, many);
  CHECK(ref.find(",0.000000,0.0000000,inf") != std::string::npos);  // the reference against itself
  auto mean_abs = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    return std::stod(f[f.size() - 2]);
  };
  CHECK(mean_abs(many) < mean_abs(few));
  CHECK(vrgraph("tradeoff " + (dir / "g.yaml").string() + " --pass nope --reference samples=disc --setting taps=4")
            .status == 2);
}

TEST_CASE("tradeoff --sweep measures every setting at each value of another parameter") {
  const fs::path dir = temp_dir("tradeoff_sweep");
  write_text(dir / "g.yaml", "vrgraph: 1\ndisplay: guenter_1080p_590mm\ninputs: {color: {channels: rgba, size: [64, 48]}, z: z}\npasses:\n"
                             "  - {name: d, type: dof, in: {color: color, depth: z}, out: {dst: out}, "
                             "params: {focus_mm: 600}}\noutputs: [out]\n");
  io::write_exr((dir / "z.exr").string(), io::ImageF::filled(64, 48, 1, 1200.0f));
  const std::string base = "tradeoff " + (dir / "g.yaml").string() + " --input z=" + (dir / "z.exr").string() +
                           " --pass d --reference samples=disc --setting samples=spiral,taps=4 --frames 1 --warmup 0";
  const Result r = vrgraph(base + " --sweep pupil_mm=0,4 --csv " + (dir / "t.csv").string() + " --plot " +
                           (dir / "t.svg").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  std::ifstream csv(dir / "t.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  REQUIRE(lines.size() == 5);
  CHECK(lines[0] == "\"pupil_mm\",setting,ms,time_ratio,max_abs,mean_abs,psnr_db");
  // With no pupil nothing blurs, so the spiral's output is the disc's; with a 4 mm pupil (a 3.7 px circle of
  // confusion at 1200 mm focused at 600 mm) four taps are not the disc.
  CHECK(lines[1].rfind("\"0\",\"samples=disc (reference)\",", 0) == 0);
  CHECK(lines[2].rfind("\"0\",\"samples=spiral,taps=4\",", 0) == 0);
  CHECK(lines[2].find(",0.000000,0.0000000,inf") != std::string::npos);
  CHECK(lines[4].rfind("\"4\",\"samples=spiral,taps=4\",", 0) == 0);
  CHECK(lines[4].find(",0.000000,0.0000000,inf") == std::string::npos);
  CHECK(fs::exists(dir / "t.svg"));
  Result bad = vrgraph(base + " --sweep pupil_mm");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--sweep 'pupil_mm' is not K=V1,V2,...") != std::string::npos);
  bad = vrgraph(base + " --sweep taps=4,8");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--sweep varies 'taps', which setting 'samples=spiral,taps=4' also sets") != std::string::npos);
  bad = vrgraph(base + " --sweep pupil_mm=2,4 --set d.pupil_mm=8");
  CHECK(bad.status == 2);
  CHECK(bad.out.find("--sweep varies 'pupil_mm', which --set d.pupil_mm=8 also sets") != std::string::npos);
}

TEST_CASE("tradeoff refuses a setting that changes the output's size") {
  const fs::path dir = temp_dir("tradeoff_size");
  write_text(dir / "g.yaml", "vrgraph: 1\nscene: {preset: single, tessellation: 2}\npasses:\n"
                             "  - {name: r, type: raster, out: {color: c}, params: {size: [32, 24]}}\noutputs: [c]\n");
  const Result r = vrgraph("tradeoff " + (dir / "g.yaml").string() + " --pass r --reference shading=phong "
                           "--setting size=[16,12] --frames 1 --warmup 0");
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK(r.out.find("setting 'size=[16,12]' changes the output's size or channels; it cannot be compared") !=
        std::string::npos);
}

TEST_CASE("distortion coefficients that fold the image are a profile error with exit 2") {
  // Polynomial k1 = -0.5: d(r·g(r))/dr = 1 - 1.5 r² vanishes at r = sqrt(2/3) = 0.816497, inside Cardboard's field.
  const Result r = vrgraph("optics cardboard_v1 --set distortion.coefficients=[-0.5]");
  CHECK(r.status == 2);
  CHECK(r.out.find("distortion coefficients fold the image: d(r·g(r))/dr reaches 0 at r = 0.816497") != std::string::npos);
  CHECK(vrgraph("optics cardboard_v1").status == 0);
}
