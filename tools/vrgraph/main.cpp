// vrgraph: check, run and benchmark render graphs; list pass types.
#include <cstdio>

#include <CLI/CLI.hpp>

#include "cmd_optics.hpp"
#include "cmd_track.hpp"
#include "commands.hpp"
#include "graph/context.hpp"
#include "core/diagnostics.hpp"
#include "tool_main.hpp"

using namespace vrg;

namespace {

void add_graph_options(CLI::App* cmd, tool::GraphArgs& g) {
  cmd->add_option("GRAPH", g.graph, "the graph file (YAML, see configs/graphs)")->required();
  cmd->add_option("--set", g.sets, "override: PASS.PARAM=VALUE, display.KEY=VALUE or scene.KEY=VALUE")
      ->type_name("K=V");
}

void add_run_options(CLI::App* cmd, tool::RunArgs& r) {
  add_graph_options(cmd, r.graph);
  cmd->add_option("--input", r.graph.inputs, "bind a graph input to an EXR file")->type_name("NAME=FILE");
  cmd->add_option("--device", r.device, "auto (discrete, integrated GPU, then CPU), cpu, gpu or a device index")
      ->capture_default_str();
  // Live frames (docs/live.md): each frame gets the head pose and gaze of its display time, frame / fps.
  cmd->add_option("--motion", r.motion.motion,
                  "head motion: yaw:DEG_PER_S, pitch:DEG_PER_S, roll:DEG_PER_S, nod:AMPLITUDE_DEG[:PERIOD_S], "
                  "shake:AMPLITUDE_DEG[:PERIOD_S] (positive yaw turns left)")
      ->type_name("SPEC");
  cmd->add_option("--pose-path", r.motion.pose_path,
                  "head poses over time: a CSV of t_s,x_mm,y_mm,z_mm,qw,qx,qy,qz (linear and slerp between rows)")
      ->type_name("FILE");
  cmd->add_option("--gaze-path", r.motion.gaze_path,
                  "gaze over time: a CSV of t_s,u,v or t_s,u_left,v_left,u_right,v_right (image coordinates in [0, 1])")
      ->type_name("FILE");
  cmd->add_option("--tracker", r.motion.tracker,
                  "head pose from a headset tracker: auto (the first Rift found), replay:FILE (a recording, frame i "
                  "at i / fps seconds into it), VID:PID or a hidraw path (docs/tracking.md)")
      ->type_name("SPEC");
  cmd->add_option("--fps", r.motion.source.fps, "frame rate: frame i is displayed at i / fps seconds")
      ->capture_default_str();
  cmd->add_option("--frames-in-flight", r.frames_in_flight, "frames the host may submit before the oldest completes (bench measures 1 to this many)")
      ->check(CLI::Range(1, 8))->capture_default_str();
  cmd->add_option("--recording", r.recording,
                  "when-changed: record each frame slot once and again only when its commands change; every-frame; "
                  "bench also takes both (measures each)")
      ->check(CLI::IsMember({"when-changed", "every-frame", "both"}))->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vrgraph: Vulkan compute post-processing for VR and stereo displays.\n"
               "Compose render graphs in YAML, validate them, run them on EXR inputs, benchmark every pass."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");

  tool::GraphArgs check_args;
  bool check_json = false;
  CLI::App* check = app.add_subcommand("check", "validate a graph and explain its plan (creates no Vulkan device)");
  add_graph_options(check, check_args);
  check->add_option("--input", check_args.inputs, "bind an input EXR (only its header is read) for real sizes")
      ->type_name("NAME=FILE");
  check->add_flag("--json", check_json, "print the plan as one JSON document (docs/check-json.md)");
  check->add_option("--swapchain", check_args.swapchains,
                    "plan OUTPUT as written into a swapchain's images of FORMAT (bgra8_srgb, bgra8, rgba8_srgb, rgba8, "
                    "rgba16f): shows the conversion the compiler inserts (docs/live.md)")
      ->type_name("OUTPUT=FORMAT");

  tool::RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "run a graph and write its outputs");
  add_run_options(run, run_args);
  run->add_option("--output", run_args.outputs, "write output NAME to FILE (.exr half RGBA / float Z, or .png preview)")
      ->type_name("NAME=FILE");
  run->add_option("--out-dir", run_args.out_dir,
                  "folder for every output, as NAME.exr, when no --output names files (with --output only those are "
                  "written)")
      ->capture_default_str();
  run->add_option("--frames", run_args.frames, "frames to run (outputs are of the last)")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  run->add_flag("--timings", run_args.timings, "print per-pass times of the last frame (one frame in flight)");
  run->add_flag("--every-frame", run_args.every_frame,
                "write every frame's outputs, numbered: NAME_00000.exr, NAME_00001.exr, ... (with --preview also PNG)");
  run->add_flag("--preview", run_args.preview, "also write an 8-bit sRGB NAME.png beside every NAME.exr output");
  run->add_flag("--json", run_args.json, "with --timings: print them as JSON");

  tool::RunArgs bench_args;
  bench_args.frames = 20;
  CLI::App* bench = app.add_subcommand("bench", "time every pass over many frames (median, p95, min, max)");
  add_run_options(bench, bench_args);
  bench->add_option("--frames", bench_args.frames, "timed frames")->check(CLI::Range(1, 100000))->capture_default_str();
  bench->add_option("--warmup", bench_args.warmup, "untimed frames first")->check(CLI::Range(0, 1000))
      ->capture_default_str();
  bench->add_flag("--json", bench_args.json, "print the results as JSON");
  bench->add_flag("--wall-clock", bench_args.wall_clock,
                  "time every step by submit-to-fence wall clock instead of GPU timestamps (each step submitted alone)");

  tool::TradeoffArgs trade;
  CLI::App* tradeoff = app.add_subcommand(
      "tradeoff", "time and error of a pass's quality settings against a reference setting (speed/accuracy trade)");
  add_graph_options(tradeoff, trade.graph);
  tradeoff->add_option("--input", trade.graph.inputs, "bind a graph input to an EXR file (else white noise)")
      ->type_name("NAME=FILE");
  tradeoff->add_option("--pass", trade.pass, "the pass whose parameters vary")->required();
  tradeoff->add_option("--reference", trade.reference, "the exact setting, K=V[,K=V] (for example samples=disc)")
      ->required();
  tradeoff->add_option("--setting", trade.settings, "a setting to measure, K=V[,K=V]; repeat for several")
      ->required()->type_name("K=V[,K=V]");
  tradeoff->add_option("--sweep", trade.sweep,
                       "another parameter of the pass, K=V1,V2,...: every setting and the reference at each value "
                       "(for example pupil_mm=2,4,8,12); the plot is then time against it")
      ->type_name("K=V1,V2,...");
  tradeoff->add_option("--frames", trade.frames, "timed frames per setting")->check(CLI::Range(1, 10000))
      ->capture_default_str();
  tradeoff->add_option("--warmup", trade.warmup, "untimed frames first")->check(CLI::Range(0, 1000))->capture_default_str();
  tradeoff->add_option("--device", trade.device, "auto, cpu, gpu or a device index")->capture_default_str();
  tradeoff->add_option("--csv", trade.csv, "write the table as CSV");
  tradeoff->add_option("--plot", trade.plot, "write error against time as SVG (with --sweep: time against the swept value)");

  bool passes_json = false;
  CLI::App* passes = app.add_subcommand("passes", "list pass types, their slots and parameter schemas");
  bool passes_markdown = false;
  passes->add_flag("--json", passes_json, "as JSON");
  passes->add_flag("--markdown", passes_markdown, "as the Markdown of docs/passes.md");

  std::string optics_profile;
  std::vector<std::string> optics_sets;
  bool optics_json = false;
  CLI::App* optics = app.add_subcommand("optics", "what a display or headset profile implies (pitch, MAR, frusta, fields of view)");
  optics->add_option("PROFILE", optics_profile, "a profile name from configs/displays or configs/headsets, or a path")
      ->required();
  optics->add_option("--set", optics_sets, "override a profile field: KEY=VALUE or display.KEY=VALUE")->type_name("K=V");
  optics->add_flag("--json", optics_json, "as one JSON object");

  tool::TrackArgs track_args;
  CLI::App* track = app.add_subcommand("track", "the headset tracker over HID: list, record, replay, fused orientation");
  tool::add_track_options(track, track_args);

  if (const auto done = tool::parse_command_line(app, argc, argv, "vrgraph")) return *done;
  return tool::run_reporting_errors("vrgraph", [&] {
    if (*check) return tool::cmd_check(check_args, check_json);
    if (*run) return tool::cmd_run(run_args);
    if (*bench) return tool::cmd_bench(bench_args);
    if (*tradeoff) return tool::cmd_tradeoff(trade);
    if (*passes) return tool::cmd_passes(passes_json, passes_markdown);
    if (*optics) return tool::cmd_optics(optics_profile, optics_sets, optics_json, graph::default_config_dirs());
    if (*track) return tool::cmd_track(track_args);
    return 0;
  });
}
