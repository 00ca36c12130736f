#include <cstdio>
#include <functional>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/json_text.hpp"
#include "core/out_of_memory.hpp"
#include "core/printable.hpp"
#include "tracker_input.hpp"
#include "core/spelling.hpp"
#include "core/text.hpp"
#include "gpu/context.hpp"
#include "graph/executor.hpp"
#include "io/exr.hpp"
#include "io/output_batch.hpp"
#include "io/png.hpp"
#include "out_dir.hpp"

namespace vrg::tool {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The PNG preview written beside FILE.exr (or FILE.png itself).
std::string preview_of(const std::string& path) {
  return ends_with(path, ".exr") ? path.substr(0, path.size() - 4) + ".png" : path;
}

// Where each graph output goes: --output NAME=FILE, or OUT_DIR/NAME.exr. Checked before anything runs: no output
// bound twice, no file written twice (a --preview PNG included), and an --out-dir that can be a folder.
std::map<std::string, std::string> output_paths(const RunArgs& args, const graph::Plan& plan) {
  Diagnostics diag;
  std::map<std::string, std::string> paths, binding_of;  // output -> file; output -> the --output that bound it
  for (const std::string& b : args.outputs) {
    auto [name, file] = split_binding(b, "--output");
    const SourceLoc loc{"--output " + b, 0, 0};
    if (plan.find_resource(name) < 0 || std::find(plan.outputs.begin(), plan.outputs.end(), name) == plan.outputs.end())
      diag.error(loc, "the graph has no output named '" + name + "'" + did_you_mean(name, plan.outputs));
    else if (!ends_with(file, ".exr") && !ends_with(file, ".png"))
      diag.error(loc, "output file '" + file + "' must end in .exr (half RGBA, float Z) or .png (8-bit sRGB preview)");
    else if (binding_of.count(name))
      diag.error(loc, "output '" + name + "' is bound twice: by " + binding_of[name] + " and by --output " + b);
    else
      paths[name] = file, binding_of[name] = "--output " + b;
  }
  if (args.outputs.empty()) {
    // An empty --out-dir is refused with the command line (tool::option_given_empty).
    if (std::filesystem::exists(args.out_dir) && !std::filesystem::is_directory(args.out_dir))
      diag.error({"--out-dir " + args.out_dir, 0, 0}, "'" + args.out_dir + "' exists and is not a folder");
    for (const std::string& o : plan.outputs) {
      paths[o] = (std::filesystem::path(args.out_dir) / (o + ".exr")).string();
      binding_of[o] = "the output '" + o + "' in --out-dir";
    }
  }
  std::map<std::string, std::string> writer_of;  // file, as the OS resolves it -> what writes it
  for (const auto& [name, file] : paths) {
    std::vector<std::string> files{file};
    if (args.preview && ends_with(file, ".exr")) files.push_back(preview_of(file));
    for (const std::string& f : files) {
      const std::string who = (f == file ? "" : "the preview of ") + binding_of[name];
      if (auto [it, fresh] = writer_of.emplace(io::resolved_output_path(f), who); !fresh)
        diag.error({"--output", 0, 0}, "'" + f + "' would be written twice: by " + it->second + " and by " + who);
    }
  }
  if (diag.has_errors()) throw InputError(diag);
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
    std::printf("%s\n", json_text(j).c_str());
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

// Encodes one output (and its PNG preview beside an EXR when asked) into `batch`, and what it will say it wrote.
void add_output(io::OutputBatch& batch, std::vector<std::string>& written, const std::string& path,
                const std::string& name, const graph::PlannedResource& r, bool preview,
                const std::function<io::ImageF()>& read) {
  const std::string size = extent_string(r.size), format(format_name(r.format));
  with_memory_context("reading back and encoding output '" + name + "' (" + size + " " + format + ", " +
                          human_bytes(r.bytes) + ")", [&] {
    const io::ImageF img = read();
    const std::string png = preview_of(path);
    if (path != png) {
      batch.add(path, io::encode_exr(path, img));
      written.push_back(path + " (" + size + " " + format + ")");
    }
    if (path == png || preview) {
      batch.add(png, io::encode_png(png, img));
      written.push_back(png + " (" + size + (img.channels == 1 ? " 8-bit depth preview)" : " 8-bit sRGB preview)"));
    }
  });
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
  // With --timings each frame waits for the one before, so that its submit-to-fence time is its own (docs/live.md).
  options.frames_in_flight = args.timings ? 1 : args.frames_in_flight;
  options.recording = parse_recording(args.recording);
  options.step_timing = args.timings ? graph::StepTiming::automatic : graph::StepTiming::none;
  graph::Executor ex(ctx, s.plan, options);
  ex.upload_inputs(s.input_images);
  graph::FrameTiming last;
  long long written_frames = 0;
  // Outputs go in as a batch: every file is encoded and written to its temporary first, then all are renamed into
  // place. With --every-frame each frame's files are one batch.
  OutDir out_dir(args.out_dir, args.outputs.empty());
  io::OutputBatch batch;
  std::vector<std::string> written;
  auto take = [&](std::vector<graph::CompletedFrame> done) {
    for (graph::CompletedFrame& f : done) {
      last = f.timing;
      if (!args.every_frame) continue;
      io::OutputBatch frame_batch;
      std::vector<std::string> frame_written;
      for (const auto& [name, path] : paths)
        add_output(frame_batch, frame_written, numbered(path, f.timing.frame), name,
                   s.plan.resources[size_t(s.plan.find_resource(name))], args.preview,
                   [&, n = name] { return f.outputs.at(n); });
      frame_batch.commit();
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
      written.push_back(std::to_string(written_frames) + " frames of " + name + " as " + numbered(path, 0) + " ... " +
                        numbered(path, args.frames - 1));
  } else {
    for (const auto& [name, path] : paths)
      add_output(batch, written, path, name, s.plan.resources[size_t(s.plan.find_resource(name))], args.preview,
                 [&, n = name] { return ex.read_output(n); });
  }
  batch.commit();
  out_dir.keep();
  for (const std::string& w : written) std::fprintf(stderr, "wrote %s\n", printable(w).c_str());
  if (args.timings) print_timings(s.plan, ex, last, args.json);
  return finish_with_validation(0, ctx.validation_errors());
}

}  // namespace vrg::tool
