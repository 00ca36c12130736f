// Live frames through the tools (docs/live.md): motions and path files, numbered outputs, the frames-in-flight
// bench, the conversion into a swapchain's images that check shows, and every bad-input path with exit 2.
#include <catch2/catch.hpp>

#include <filesystem>

#include "run_tool.hpp"
#include <nlohmann/json.hpp>

#include "io/exr.hpp"

namespace fs = std::filesystem;
using namespace vrg;
using namespace vrg::test;

namespace {
const std::string kSmall = " --set display.resolution=[192,108]";
}

TEST_CASE("run writes one numbered file per frame of a turning head, and the frames turn") {
  const fs::path dir = temp_dir("every_frame");
  const Result r = vrgraph("run " + src("configs/graphs/anaglyph.yaml") + kSmall +
                           " --frames 6 --fps 10 --motion yaw:90 --every-frame --out-dir " + dir.string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("wrote 6 frames of anaglyph as " + (dir / "anaglyph_00000.exr").string() + " ... " +
                   (dir / "anaglyph_00005.exr").string()) != std::string::npos);
  for (int f = 0; f < 6; ++f) CHECK(fs::exists(dir / ("left_eye_0000" + std::to_string(f) + ".exr")));
  const io::ImageF first = io::read_exr_rgba((dir / "left_eye_00000.exr").string());
  const io::ImageF last = io::read_exr_rgba((dir / "left_eye_00005.exr").string());
  CHECK(first.data != last.data);  // 45 degrees later
}

TEST_CASE("run follows a pose path and a gaze path") {
  // A panel large enough that the fovea is smaller than the eye, so that the gaze moves it.
  const std::string kFoveated = " --set display.resolution=[864,480]";
  const fs::path dir = temp_dir("paths");
  write_text(dir / "poses.csv", "t_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,50,0,0,0.9961947,0,0.0871557,0\n");
  write_text(dir / "gaze.csv", "t_s,u,v\n0,0.3,0.3\n1,0.7,0.6\n");
  const Result r = vrgraph("run " + src("configs/graphs/headset_layered.yaml") + kFoveated +
                           " --frames 3 --fps 2 --pose-path " + (dir / "poses.csv").string() + " --gaze-path " +
                           (dir / "gaze.csv").string() + " --every-frame --output panel=" + (dir / "panel.exr").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  // Frame 2 is at t = 1 s, the paths' last row: it must be the frame a run held at that pose and gaze draws, and
  // differ from frame 0 (the paths' first row).
  // Held at one end of each path, a run of one frame: both at the end must give frame 2, and either at its start
  // must not (so each path counts).
  write_text(dir / "pose_start.csv", "t_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,0,0,0,1,0,0,0\n");
  write_text(dir / "pose_end.csv", "t_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n0,50,0,0,0.9961947,0,0.0871557,0\n1,50,0,0,0.9961947,0,0.0871557,0\n");
  write_text(dir / "gaze_start.csv", "t_s,u,v\n0,0.3,0.3\n1,0.3,0.3\n");
  write_text(dir / "gaze_end.csv", "t_s,u,v\n0,0.7,0.6\n1,0.7,0.6\n");
  auto held = [&](const std::string& pose, const std::string& gaze) {
    const fs::path out = dir / (pose + "_" + gaze + ".exr");
    const Result h = vrgraph("run " + src("configs/graphs/headset_layered.yaml") + kFoveated +
                             " --frames 1 --pose-path " + (dir / (pose + ".csv")).string() + " --gaze-path " +
                             (dir / (gaze + ".csv")).string() + " --output panel=" + out.string());
    INFO(h.out);
    REQUIRE(h.status == 0);
    return io::read_exr_rgba(out.string()).data;
  };
  const io::ImageF first = io::read_exr_rgba((dir / "panel_00000.exr").string());
  const io::ImageF last = io::read_exr_rgba((dir / "panel_00002.exr").string());
  CHECK(held("pose_end", "gaze_end") == last.data);
  CHECK(held("pose_start", "gaze_end") != last.data);
  CHECK(held("pose_end", "gaze_start") != last.data);
  CHECK(held("pose_start", "gaze_start") == first.data);
}

TEST_CASE("bad motions and path files are exit 2 naming the option or the file and line") {
  const fs::path dir = temp_dir("bad_paths");
  write_text(dir / "poses.csv", "0,0,0,0,1,0,0,0\n0.5,0,0,0,1,0,0,0\n0.4,0,0,0,1,0,0,0\n");
  write_text(dir / "gaze.csv", "0,0.5,0.5\n1,0.5,1.2\n");
  const std::string graph = "run " + src("configs/graphs/anaglyph.yaml") + kSmall + " --frames 2 ";
  Result r = vrgraph(graph + "--pose-path " + (dir / "poses.csv").string());
  CHECK(r.status == 2);
  CHECK(r.out.find((dir / "poses.csv").string() + ":3:1: error: time 0.400000 s does not follow 0.500000 s") !=
        std::string::npos);
  r = vrgraph(graph + "--gaze-path " + (dir / "gaze.csv").string());
  CHECK(r.status == 2);
  CHECK(r.out.find((dir / "gaze.csv").string() + ":2:1: error: the gaze must lie on the image") != std::string::npos);
  r = vrgraph(graph + "--motion twirl:3");
  CHECK(r.status == 2);
  CHECK(r.out.find("--motion twirl:3: unknown motion 'twirl'") != std::string::npos);
  r = vrgraph(graph + "--motion yaw:10 --pose-path " + (dir / "poses.csv").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("give one head motion") != std::string::npos);
  r = vrgraph(graph + "--fps -5");
  CHECK(r.status == 2);
  CHECK(r.out.find("--fps must be") != std::string::npos);
  r = vrgraph(graph + "--pose-path " + (dir / "missing.csv").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("missing.csv") != std::string::npos);
}

TEST_CASE("check shows the conversion into a swapchain's images and refuses bad swapchain arguments") {
  Result r = vrgraph("check " + src("configs/graphs/headset_layered.yaml") + " --swapchain panel=bgra8_srgb");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("panel:present present         in: src=panel:src  out: dst=panel  (inserted: a different image "
                   "each frame") != std::string::npos);
  CHECK(r.out.find("end of each frame, to the caller: 'panel' COLOR_ATTACHMENT -> PRESENT_SRC") != std::string::npos);
  r = vrgraph("check " + src("configs/graphs/headset_layered.yaml") + " --swapchain panel=bgr5");
  CHECK(r.status == 2);
  CHECK(r.out.find("--swapchain panel=bgr5: error: unknown format 'bgr5'") != std::string::npos);
  r = vrgraph("check " + src("configs/graphs/headset_layered.yaml") + " --swapchain panl=bgra8_srgb");
  CHECK(r.status == 2);
  CHECK(r.out.find("'panl' is not an output of the graph (did you mean 'panel'?)") != std::string::npos);
  r = vrgraph("check " + src("configs/graphs/headset_layered.yaml") + " --swapchain panel");
  CHECK(r.status == 2);
  CHECK(r.out.find("--swapchain panel: expected OUTPUT=FORMAT") != std::string::npos);
}

TEST_CASE("bench reports frames per second with one and two frames in flight") {
  const Result r = vrgraph("bench " + src("configs/graphs/anaglyph.yaml") + kSmall +
                           " --frames 10 --warmup 1 --motion yaw:90 --json");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const std::string json = r.out.substr(r.out.find('{'));
  const auto j = nlohmann::json::parse(json);
  REQUIRE(j["frames_in_flight"].size() == 2);
  for (int n = 0; n < 2; ++n) {
    const auto& row = j["frames_in_flight"][n];
    CHECK(row["in_flight"] == n + 1);
    CHECK(row["frames_per_second"].get<double>() > 0);
    CHECK(row["median_ms"].get<double>() <= row["p95_ms"].get<double>());
    CHECK(row["p95_ms"].get<double>() <= row["p99_ms"].get<double>());
    CHECK(row["p99_ms"].get<double>() <= row["max_ms"].get<double>());
  }
  CHECK(j["motion"] == true);
}

TEST_CASE("a run driven by a replayed tracker recording turns with it") {
  // configs/tracking/rift_dk2_synthetic.txt: still for 1 s, a turn 90 degrees left by 2.5 s, a nod, a turn back.
  const fs::path dir = temp_dir("tracker");
  const Result r = vrgraph("run " + src("configs/graphs/anaglyph.yaml") + " --set display.resolution=[240,135]" +
                           " --frames 60 --fps 10 --tracker replay:" + src("configs/tracking/rift_dk2_synthetic.txt") +
                           " --every-frame --output left_eye=" + (dir / "l.exr").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  auto lit = [&](int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "l_%05d.exr", frame);
    const io::ImageF img = io::read_exr_rgba((dir / name).string());
    double n = 0, x = 0;
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t i = 0; i < img.width; ++i)
        if (img.at(i, y, 0) + img.at(i, y, 1) + img.at(i, y, 2) > 0) n += 1, x += i;
    return std::pair{n, n > 0 ? x / n : 0.0};
  };
  const auto start = lit(0), turning = lit(14), away = lit(25), back = lit(59);
  CHECK(start.first > 100);
  CHECK(turning.second > start.second + 20);  // turning left: the teapots move right
  CHECK(away.first == 0);                     // 90 degrees left: out of view
  CHECK(back.first > 100);
  CHECK(std::abs(back.second - start.second) < 10);
}

TEST_CASE("a tracker that is not there is a clear error") {
  const Result r = vrgraph("run " + src("configs/graphs/anaglyph.yaml") + kSmall + " --tracker replay:/nonexistent.txt");
  CHECK(r.status == 2);
  CHECK(r.out.find("/nonexistent.txt") != std::string::npos);
  const Result both = vrgraph("run " + src("configs/graphs/anaglyph.yaml") + kSmall + " --motion yaw:10 --tracker replay:" +
                              src("configs/tracking/rift_dk2_synthetic.txt"));
  CHECK(both.status == 2);
  CHECK(both.out.find("give one head motion") != std::string::npos);
}
