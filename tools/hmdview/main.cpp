// hmdview: the headset display (docs/hmdview.md). A window on the headset's panel (extended mode) or the desktop,
// the tracker's predicted pose every frame, the graph drawn into the swapchain with timewarp, frame statistics.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "core/diagnostics.hpp"
#include "display.hpp"
#include "tool_main.hpp"
#include "tracking/pose_source.hpp"

using namespace vrg;

int main(int argc, char** argv) {
  CLI::App app{"hmdview: the headset display. Renders a graph's panel image for the newest head pose every frame,\n"
               "pre-warped for the lenses, into a window on the headset's panel or the desktop."};
  hmdview::HmdviewArgs a;
  std::string timewarp = "on";
  app.add_option("--graph", a.graph, "a graph whose output is a panel image (default configs/graphs/headset_layered.yaml)");
  app.add_option("--profile", a.profile, "a display or headset profile instead of the graph's (for example rift_dk2)");
  app.add_option("--set", a.sets, "override: PASS.PARAM=VALUE, display.KEY=VALUE or scene.KEY=VALUE")->type_name("K=V");
  app.add_option("--output", a.output, "the graph output to show (default: its first)");
  auto* monitor = app.add_option("--monitor", a.monitor, "borderless fullscreen on this monitor (name or index), at its own mode");
  app.add_option("--window", a.window, "a window of this size (default: the panel, scaled to fit)")
      ->type_name("WxH")->excludes(monitor);
  auto* tracker = app.add_option("--tracker", a.head.tracker,
                                 "the head pose: auto (the first headset found), replay:FILE (a recording, in real time)");
  app.add_flag("--mouse", a.head.mouse, "look around by dragging with the left mouse button")->excludes(tracker);
  app.add_flag("--as-fast-as-possible", a.head.as_fast_as_possible,
               "replay: frame i shows the recording at i / refresh seconds, drawn as fast as the device goes");
  app.add_option("--fps", a.fps, "with --as-fast-as-possible: the frame clock's rate (default: the monitor's refresh)")
      ->check(tool::finite_range(0.001, 10000.0));
  app.add_option("--timewarp", timewarp, "rotate the distortion's samples to the newest pose just before it runs")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  app.add_option("--present", a.present, "present mode: fifo (vsync), mailbox or immediate, where the surface has them")
      ->capture_default_str();
  app.add_option("--frames", a.frames, "stop after this many frames (0: run until the window closes)")
      ->check(CLI::Range(0, 100000000))->capture_default_str();
  app.add_option("--stats", a.stats_csv, "write per-frame statistics to this CSV")->type_name("FILE.csv");
  app.add_option("--screenshot", a.screenshots, "write frame FRAME as presented to FILE.png")->type_name("FRAME=FILE.png");
  app.add_flag("--watch", a.watch, "reload the graph when its file changes (a broken one keeps the last good graph)");
  app.add_option("--device", a.device, "auto, cpu, gpu or a device index")->capture_default_str();
  app.add_option("--frames-in-flight", a.frames_in_flight, "frames submitted before the oldest completes")
      ->check(CLI::Range(1, 4))->capture_default_str();
  if (const auto done = tool::parse_command_line(app, argc, argv, "hmdview")) return *done;
  a.timewarp = timewarp == "on";
  return tool::run_reporting_errors("hmdview", [&] {
    try {
      return hmdview::run_hmdview(a);
    } catch (const tracking::DeviceNotFound& e) {
      // No headset plugged in: what was asked for is not there (2), unlike a headset that fails (1).
      std::fprintf(stderr, "hmdview: error: %s\n", printable(e.what()).c_str());
      return int(ExitCode::invalid_input);
    }
  });
}
