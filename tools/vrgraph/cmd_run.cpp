#include <cstdio>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tracker_input.hpp"
#include "core/spelling.hpp"
#include "gpu/context.hpp"
#include "graph/executor.hpp"
#include "io/exr.hpp"
#include "io/png.hpp"

namespace vrg::tool {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Where each graph output goes: --output NAME=FILE, or OUT_DIR/NAME.exr.
std::map<std::string, std::string> output_paths(const RunArgs& args, const graph::Plan& plan) {
  Diagnostics diag;
  std::map<std::string, std::string> paths;
  for (const std::string& b : args.outputs) {
    auto [name, file] = split_binding(b, "--output");
    const SourceLoc loc{"--output " + b, 0, 0};
    if (plan.find_resource(name) < 0 || std::find(plan.outputs.begin(), plan.outputs.end(), name) == plan.outputs.end())
      diag.error(loc, "the graph has no output named '" + name + "'" + did_you_mean(name, plan.outputs));
    else if (!ends_with(file, ".exr") && !ends_with(file, ".png"))
      diag.error(loc, "output file '" + file + "' must end in .exr (half RGBA, float Z) or .png (8-bit sRGB preview)");
    else
      paths[name] = file;
  }
  if (diag.has_errors()) throw InputError(diag);
  if (!paths.empty()) return paths;
  for (const std::string& o : plan.outputs) paths[o] = (std::filesystem::path(args.out_dir) / (o + ".exr")).string();
  if (!std::filesystem::exists(args.out_dir)) {
    std::error_code ec;
    std::filesystem::create_directories(args.out_dir, ec);
    if (ec) throw RuntimeFailure("cannot create output folder '" + args.out_dir + "': " + ec.message());
  }
  return paths;
}

void check_inputs_bound(const GraphSession& s) {
  Diagnostics diag;
  for (const graph::PlannedResource& r : s.plan.resources)
    if (r.kind == graph::ResourceKind::input && r.first_step >= 0 && !s.input_images.count(r.name))
      diag.error(r.loc, "input '" + r.name + "' is not bound: add --input " + r.name + "=FILE.exr");
  if (diag.has_errors()) throw InputError(diag);
}

void print_timings(const graph::Plan& plan, const graph::Executor& ex, const graph::FrameTiming& t, bool json) {
  if (json) {
    nlohmann::json j;
    j["frame_ms"] = t.frame_ms;
    for (size_t i = 0; i < plan.passes.size(); ++i)
      j["passes"].push_back({{"name", plan.passes[i].name}, {"type", plan.passes[i].type}, {"ms", t.pass_ms[i]},
                             {"timed_by", ex.timed_by_wall_clock(int(i)) ? "wall clock" : "timestamps"}});
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("%-16s %-12s %10s\n", "pass", "type", "ms");
  for (size_t i = 0; i < plan.passes.size(); ++i)
    std::printf("%-16s %-12s %10.3f%s\n", plan.passes[i].name.c_str(), plan.passes[i].type.c_str(), t.pass_ms[i],
                ex.timed_by_wall_clock(int(i)) ? " (wall clock)" : "");
  std::printf("%-29s %10.3f (submit to fence)\n", "frame", t.frame_ms);
}

// OUT.exr -> OUT_00012.exr: one file per frame with --every-frame.
std::string numbered(const std::string& path, long long frame) {
  const size_t dot = path.rfind('.');
  char digits[16];
  std::snprintf(digits, sizeof digits, "_%05lld", frame);
  return path.substr(0, dot) + digits + path.substr(dot);
}

// Writes one output (and its PNG preview beside an EXR when asked), and says so.
void write_output(const std::string& path, const io::ImageF& img, const graph::PlannedResource& r, bool preview,
                  bool quiet) {
  std::vector<std::string> written{path};
  if (ends_with(path, ".png")) {
    io::write_png(path, img);
  } else {
    io::write_exr(path, img);
    if (preview) {
      written.push_back(path.substr(0, path.size() - 4) + ".png");
      io::write_png(written.back(), img);
    }
  }
  if (quiet) return;
  for (const std::string& w : written)
    std::fprintf(stderr, "wrote %s (%s %s)\n", w.c_str(), extent_string(r.size).c_str(),
                 std::string(format_name(r.format)).c_str());
}

graph::Recording parse_recording(const std::string& name) {
  if (name == "when-changed") return graph::Recording::when_changed;
  if (name == "every-frame") return graph::Recording::every_frame;
  throw InputError("--recording for run is when-changed or every-frame, got '" + name + "'");
}

}  // namespace

int cmd_run(const RunArgs& args) {
  GraphArgs graph_args = args.graph;
  graph_args.readback_every_frame = args.every_frame;
  GraphSession s = open_graph(graph_args, true);
  check_inputs_bound(s);
  const auto paths = output_paths(args, s.plan);
  const TrackerInput tracker = open_tracker_input(args.motion.tracker);
  const graph::FrameSource source(args.motion.options(), tracker.provider);
  gpu::Context ctx({args.device, false});
  std::fprintf(stderr, "device: %s\n", ctx.description().c_str());
  graph::ExecutorOptions options;
  options.frames_in_flight = args.frames_in_flight;
  options.recording = parse_recording(args.recording);
  options.step_timing = args.timings ? graph::StepTiming::automatic : graph::StepTiming::none;
  graph::Executor ex(ctx, s.plan, options);
  ex.upload_inputs(s.input_images);
  graph::FrameTiming last;
  long long written_frames = 0;
  auto take = [&](std::vector<graph::CompletedFrame> done) {
    for (graph::CompletedFrame& f : done) {
      last = f.timing;
      if (!args.every_frame) continue;
      for (const auto& [name, path] : paths)
        write_output(numbered(path, f.timing.frame), f.outputs.at(name),
                     s.plan.resources[size_t(s.plan.find_resource(name))], args.preview, true);
      ++written_frames;
    }
  };
  for (int f = 0; f < args.frames; ++f) {
    take(ex.submit(source.frame(f)));
    if (args.frames >= 10 && (f + 1) % std::max(1, args.frames / 10) == 0)
      std::fprintf(stderr, "frame %d/%d\n", f + 1, args.frames);
  }
  take(ex.finish());
  if (args.every_frame) {
    for (const auto& [name, path] : paths)
      std::fprintf(stderr, "wrote %lld frames of %s as %s ... %s\n", written_frames, name.c_str(),
                   numbered(path, 0).c_str(), numbered(path, args.frames - 1).c_str());
  } else {
    for (const auto& [name, path] : paths)
      write_output(path, ex.read_output(name), s.plan.resources[size_t(s.plan.find_resource(name))], args.preview, false);
  }
  if (args.timings) print_timings(s.plan, ex, last, args.json);
  return finish_with_validation(0, ctx.validation_errors());
}

}  // namespace vrg::tool
