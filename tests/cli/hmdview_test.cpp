// hmdview end to end under Xvfb with lavapipe (docs/hmdview.md): a replayed recording on the CV1 profile for 120
// frames with validation on, its screenshot against the graph's own output for that frame's pose; a resize and a
// minimise/restore recreating the swapchain (xdotool, with twm to minimise); the mouse; bad input with exit 2.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace vrg::test;

namespace {

const std::string kReplay = " --tracker replay:" + src("configs/tracking/rift_dk2_synthetic.txt");
const std::string kSmallPanel = " --set display.resolution=[432,240]";
// Waits (up to a minute: a loaded machine can be slow to start) for hmdview's window and for its first
// once-a-second progress line in out.txt, so the events that follow reach a window that is already presenting.
const std::string kWaitForFrames =
    "for i in $(seq 300); do W=$(xwininfo -root -tree | grep '\"hmdview\"' | tail -1 | awk '{print $1}');"
    " [ -n \"$W\" ] && grep -q ' fps ' out.txt && break; sleep 0.2; done\n";

// What a script prints when the virtual X server it was given does not answer.
const std::string kNoServer = "the virtual X server did not answer";

// Runs a shell script under a virtual X server (the way the README says to try hmdview without a desktop). The
// script starts once the server answers. A server that never does is the test machine's trouble, not hmdview's:
// under load two xvfb-run -a can still pick one display number, and the second's clients then reach the first's
// server without its cookie. So that case is tried once more, on another number.
Result under_xvfb(const fs::path& dir, const std::string& script) {
  write_text(dir / "run.sh", "#!/bin/bash\nset -u\ncd " + dir.string() +
                                 "\nfor i in $(seq 100); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done\n"
                                 "xdpyinfo >/dev/null 2>&1 || { echo '" + kNoServer + "'; exit 97; }\n" + script);
  fs::permissions(dir / "run.sh", fs::perms::owner_all);
  // Each test process starts its search for a free server number at its own place: tests run in parallel, and
  // two xvfb-run -a starting at the same number can race for it.
  Result r{};
  for (int attempt = 0; attempt < 2; ++attempt) {
    const std::string server = std::to_string(100 + (::getpid() + 400 * attempt) % 800);
    r = run_tool("timeout 300 xvfb-run -a -n " + server + " -s \"-screen 0 1280x1024x24\"", (dir / "run.sh").string());
    if (r.out.find(kNoServer) == std::string::npos && r.out.find("Failed to open display") == std::string::npos) break;
  }
  return r;
}

struct Png {
  int w = 0, h = 0;
  std::vector<unsigned char> px;  // RGBA
};
Png read_png(const fs::path& p) {
  Png out;
  int n = 0;
  unsigned char* data = stbi_load(p.c_str(), &out.w, &out.h, &n, 4);
  REQUIRE(data);
  out.px.assign(data, data + size_t(out.w) * size_t(out.h) * 4);
  stbi_image_free(data);
  return out;
}

}  // namespace

TEST_CASE("hmdview shows 120 frames of a replay on the CV1 panel, the screenshot is the graph's own frame") {
  const fs::path dir = temp_dir("hmdview_replay");
  const std::string hmdview = std::string(HMDVIEW_EXE) + kReplay + kSmallPanel +
                              " --as-fast-as-possible --fps 60 --frames 120 --screenshot 60=" + (dir / "shot.png").string() +
                              " --stats " + (dir / "stats.csv").string() +
                              // The user's own timewarp setting stands beside hmdview's (a key may be set once).
                              " --set panel.timewarp=true";
  const Result r = under_xvfb(dir, hmdview + "\n");
  INFO(r.out);
  REQUIRE(r.status == 0);  // a validation error would make it 1
  CHECK(r.out.find("frames: 120 in") != std::string::npos);
  CHECK(r.out.find("validation") == std::string::npos);
  REQUIRE(fs::exists(dir / "stats.csv"));
  // The summary's rate is the 119 intervals between the first present and the last, counted from the CSV's t_s.
  std::ifstream csv(dir / "stats.csv");
  std::string line;
  std::vector<double> t;
  std::getline(csv, line);
  while (std::getline(csv, line)) t.push_back(std::stod(line.substr(line.find(',') + 1)));
  REQUIRE(t.size() == 120);
  char want_fps[64];
  std::snprintf(want_fps, sizeof want_fps, "(%.1f fps)", 119.0 / (t.back() - t.front()));
  CHECK(r.out.find(want_fps) != std::string::npos);
  // The same frame from vrgraph: frame 60 of the recording at 60 frames per second.
  const Result ref = vrgraph("run " + src("configs/graphs/headset_layered.yaml") + kSmallPanel + kReplay +
                             " --fps 60 --frames 61 --every-frame --output panel=" + (dir / "ref.png").string());
  INFO(ref.out);
  REQUIRE(ref.status == 0);
  const Png shot = read_png(dir / "shot.png"), want = read_png(dir / "ref_00060.png");
  REQUIRE(shot.w == want.w);
  REQUIRE(shot.h == want.h);
  int worst = 0;
  size_t lit = 0;
  for (size_t i = 0; i < shot.px.size(); ++i) {
    if (i % 4 == 3) continue;
    worst = std::max(worst, std::abs(int(shot.px[i]) - int(want.px[i])));
    lit += want.px[i] > 0;
  }
  CHECK(lit > 10000);
  CHECK(worst <= 1);  // within one 8-bit step
}

TEST_CASE("a resize and a minimise and restore recreate the swapchain without errors") {
  const fs::path dir = temp_dir("hmdview_resize");
  fs::copy_file(src("tests/cli/twmrc"), dir / "twmrc");
  const std::string script = "LC_ALL=C twm -f twmrc >twm.log 2>&1 &\nsleep 1\n" + std::string(HMDVIEW_EXE) + kReplay +
                             kSmallPanel + " --as-fast-as-possible --frames 1000000 > out.txt 2>&1 &\n"
                             "PID=$!\n"
                             + kWaitForFrames +
                             "sleep 1; xdotool windowsize $W 640 360; sleep 2\n"
                             "xdotool windowminimize $W; sleep 2; xdotool windowmap $W; sleep 2\n"
                             "xdotool key --window $W Escape; wait $PID; echo \"hmdview exit $?\"; cat out.txt\n"
                             "kill %1\n";
  const Result r = under_xvfb(dir, script);
  INFO(r.out);
  CHECK(r.out.find("hmdview exit 0") != std::string::npos);
  CHECK(r.out.find("swapchain recreated: 640x360") != std::string::npos);
  CHECK(r.out.find("minimised: waiting") != std::string::npos);
  CHECK(r.out.find("frames: ") != std::string::npos);  // the summary of a clean quit by Esc
}

TEST_CASE("dragging with the mouse turns the view") {
  const fs::path dir = temp_dir("hmdview_mouse");
  const std::string script = std::string(HMDVIEW_EXE) + " --mouse" + kSmallPanel + " --frames 1000000 > out.txt 2>&1 &\n"
                             "PID=$!\n"
                             + kWaitForFrames +
                             "sleep 1; xdotool mousemove --window $W 200 120 mousedown 1 mousemove --window $W 120 120 "
                             "mousemove --window $W 60 120 mouseup 1; sleep 2\n"
                             "xdotool key --window $W Escape; wait $PID; echo \"hmdview exit $?\"; cat out.txt\n";
  const Result r = under_xvfb(dir, script);
  INFO(r.out);
  REQUIRE(r.out.find("hmdview exit 0") != std::string::npos);
  CHECK(r.out.find("head: the mouse") != std::string::npos);
  // Dragged 140 px to the left at 0.2 degree per pixel: the head turned 28 degrees left (a positive yaw).
  CHECK(r.out.find("mouse look: yaw 28.0, pitch 0.0 deg at the end") != std::string::npos);
}

TEST_CASE("hmdview without a display, without a headset or with a broken graph exits 2 with a clear message") {
  const fs::path dir = temp_dir("hmdview_errors");
  Result r = run_tool("env -u DISPLAY " + std::string(HMDVIEW_EXE), "--mouse --frames 1");
  CHECK(r.status == 2);
  CHECK(r.out.find("no display to open a window on") != std::string::npos);
  write_text(dir / "broken.yaml", "vrgraph: 1\npasses:\n  - {name: a, type: distrot}\noutputs: [x]\n");
  write_text(dir / "nothing.yaml", "vrgraph: 1\npasses:\n  - {name: p, type: pattern, out: {dst: a}}\noutputs: []\n");
  for (const auto& [args, said] :
       {std::pair<std::string, std::string>{"--mouse --graph " + (dir / "broken.yaml").string(), "unknown pass type 'distrot' (did you mean 'distort'?)"},
        {"--frames 1", "give --tracker auto|replay:FILE, or --mouse"},
        {"--mouse --screenshot 1=shot.jpg", "must end in .png"},
        {"--mouse --graph " + (dir / "nothing.yaml").string(), "the graph has no outputs to show"},
        {"--mouse --frames 3 --screenshot 5=shot.png", "the run has 3 frames (--frames), numbered from 0"},
        {"--mouse --fps 30", "--fps sets the frame clock of --as-fast-as-possible"}}) {
    INFO(args);
    r = run_tool(HMDVIEW_EXE, args);
    INFO(r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find(said) != std::string::npos);
  }
  r = under_xvfb(dir, std::string(HMDVIEW_EXE) + " --tracker auto --frames 1; echo \"exit $?\"\n");
  CHECK(r.out.find("exit 2") != std::string::npos);
  CHECK(r.out.find("no headset found") != std::string::npos);
}

TEST_CASE("hmdview's command-line errors carry no raw control characters") {
  const Result r = run_tool(HMDVIEW_EXE, "--mouse --frames \"$(printf '\\033[2J')\"");
  CHECK(r.status == 2);
  CHECK(r.out.find("\\x1b[2J") != std::string::npos);  // escaped, as vrgraph and foveabench print it
  CHECK(r.out.find('\x1b') == std::string::npos);
}
