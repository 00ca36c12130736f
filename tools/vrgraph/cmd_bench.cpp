// `vrgraph bench`: per-pass median, p95, min and max over --frames after --warmup, pixels written, effective
// bandwidth, and, in the same run with frames alternated, a plain compute copy of a display-sized rgba16f image,
// so each pass also reads as a multiple of that copy (machine drift cancels in the ratio).
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_throughput.hpp"
#include "commands.hpp"
#include "copy_reference.hpp"
#include "core/json_text.hpp"
#include "core/printable.hpp"
#include "tracker_input.hpp"
#include "core/stats.hpp"
#include "gpu/context.hpp"
#include "graph/compiler.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "graph/loader.hpp"
#include "passes/builtin.hpp"

namespace vrg::tool {
namespace {

Extent reference_size(const graph::Plan& plan) {
  if (plan.display) return *plan.display;
  Extent best{1920, 1080};
  uint64_t most = 0;
  for (const std::string& o : plan.outputs) {
    const Extent e = plan.resources[size_t(plan.find_resource(o))].size;
    if (e.pixels() > most) {
      most = e.pixels();
      best = e;
    }
  }
  return best;
}

struct PassStats {
  Summary ms;
  uint64_t pixels_written = 0;
  uint64_t bytes_touched = 0;
};

PassStats pass_stats(const graph::Plan& plan, int pass, const std::vector<double>& ms) {
  PassStats s;
  s.ms = summarize(ms);
  const graph::PlannedPass& p = plan.passes[size_t(pass)];
  for (const auto& [slot, r] : p.outputs) s.pixels_written += plan.resources[size_t(r)].size.pixels();
  for (int k = 0; k < p.step_count; ++k)
    for (const graph::StepResourceUse& u : plan.steps[size_t(p.first_step + k)].uses)
      s.bytes_touched += plan.resources[size_t(u.resource)].bytes;
  return s;
}

// A step's floor (PassSchema::floor_bytes: the fewest bytes it must read and write) as copies of the reference
// image, which reads and writes 16 bytes per pixel (rgba16f); 0: the pass gives no estimate.
double step_floor(const graph::Plan& plan, size_t step, Extent ref) {
  const graph::PlannedStep& st = plan.steps[step];
  const graph::PlannedPass& p = plan.passes[size_t(st.pass)];
  const graph::StepFloorFn& floor = st.floor_bytes ? st.floor_bytes
                                    : p.pass_type         ? p.pass_type->schema.floor_bytes
                                                          : graph::StepFloorFn{};
  if (!floor) return 0;
  auto resource = [&](const std::string& slot) -> const graph::PlannedResource* {
    for (const std::map<std::string, int>* m : {&p.inputs, &p.outputs, &p.scratch})
      if (const auto it = m->find(slot); it != m->end() && it->second >= 0) return &plan.resources[size_t(it->second)];
    return nullptr;
  };
  // A layer set read in place of its composite (graph/plan.hpp, PlannedResource::layers) is no one image: what
  // reading it must cost depends on the frame's layers, so a floor that counts it has no estimate.
  bool layered = false;
  auto pixels = [&](const std::string& slot) -> uint64_t {
    const graph::PlannedResource* r = resource(slot);
    layered |= r && r->layered();
    return r && !r->buffer ? r->size.pixels() : 0;
  };
  auto bytes = [&](const std::string& slot) -> uint64_t {
    const graph::PlannedResource* r = resource(slot);
    layered |= r && r->layered();
    return r && !r->buffer ? r->size.pixels() * uint64_t(format_bytes_per_pixel(r->format)) : 0;
  };
  const double copies = floor({p.params, st.name, pixels, bytes}) / (16.0 * double(ref.pixels()));
  return layered ? 0.0 : copies;
}

double pass_floor(const graph::Plan& plan, int pass, Extent ref) {
  const graph::PlannedPass& p = plan.passes[size_t(pass)];
  double sum = 0;
  for (int k = 0; k < p.step_count; ++k) sum += step_floor(plan, size_t(p.first_step + k), ref);
  return sum;
}

// "  1.50", or "     -" where there is no estimate.
std::string floor_text(double copies) {
  char text[16];
  if (copies > 0) std::snprintf(text, sizeof text, "%6.2f", copies);
  else std::snprintf(text, sizeof text, "%6s", "-");
  return text;
}

double gb_per_s(uint64_t bytes, double ms) { return ms > 0 ? double(bytes) / (ms * 1e-3) / 1e9 : 0.0; }

}  // namespace

int cmd_bench(const RunArgs& args) {
  GraphSession s = open_graph(args.graph, true);
  for (const std::string& name : fill_missing_inputs(s))
    std::fprintf(stderr, "note: input '%s' is not bound; benchmarking it as white noise\n", name.c_str());
  const Extent ref = reference_size(s.plan);
  const graph::Plan reference = copy_reference_plan(ref);

  const TrackerInput tracker = open_tracker_input(args.motion.tracker);
  const graph::FrameSource source(args.motion.options(), tracker.provider);
  gpu::Context ctx({args.device, false});
  std::fprintf(stderr, "device: %s\n", ctx.description().c_str());
  graph::ExecutorOptions timing;
  timing.step_timing = args.wall_clock ? graph::StepTiming::wall_clock : graph::StepTiming::automatic;
  graph::Executor ex(ctx, s.plan, timing), copy(ctx, reference, timing);
  ex.upload_inputs(s.input_images);
  copy.upload_inputs({});
  std::vector<std::vector<double>> pass_ms(s.plan.passes.size()), step_ms(s.plan.steps.size());
  std::vector<double> frame_ms, copy_ms;
  const int copy_pass = reference.find_pass(kCopyReferencePass);
  for (int f = 0; f < args.warmup + args.frames; ++f) {
    // Alternate graph and reference frame by frame, so slow drift of the machine affects both alike.
    const graph::FrameTiming t = ex.run_frame(source.frame(f));
    const graph::FrameTiming c = copy.run_frame();
    if (f < args.warmup) continue;
    for (size_t i = 0; i < pass_ms.size(); ++i) pass_ms[i].push_back(t.pass_ms[i]);
    for (size_t i = 0; i < step_ms.size(); ++i) step_ms[i].push_back(t.step_ms[i]);
    frame_ms.push_back(t.frame_ms);
    copy_ms.push_back(c.pass_ms[size_t(copy_pass)]);
    if (args.frames >= 20 && (f - args.warmup + 1) % (args.frames / 4) == 0)
      std::fprintf(stderr, "frame %d/%d\n", f - args.warmup + 1, args.frames);
  }
  const Summary frame = summarize(frame_ms), cp = summarize(copy_ms);
  if (args.frames >= 20)  // a long run says what it does next
    std::fprintf(stderr, "frames in flight: 1 to %d, %d frames each\n", args.frames_in_flight, args.frames);
  std::vector<graph::Recording> recordings;
  if (args.recording != "every-frame") recordings.push_back(graph::Recording::when_changed);
  if (args.recording != "when-changed") recordings.push_back(graph::Recording::every_frame);
  const std::vector<ThroughputResult> live =
      measure_throughput(ctx, s.plan, s.input_images, source, args.frames, args.warmup, args.frames_in_flight, recordings);
  const uint64_t copy_bytes = 2 * ref.pixels() * 8;

  if (args.json) {
    nlohmann::json j;
    j["graph"] = s.plan.graph_path;
    j["device"] = ctx.description();
    j["frames"] = args.frames;
    j["warmup"] = args.warmup;
    auto summary_json = [](const Summary& x) {
      return nlohmann::json{{"median_ms", x.median}, {"p95_ms", x.p95}, {"min_ms", x.min}, {"max_ms", x.max}};
    };
    for (size_t i = 0; i < s.plan.passes.size(); ++i) {
      const PassStats ps = pass_stats(s.plan, int(i), pass_ms[i]);
      nlohmann::json jp = summary_json(ps.ms);
      jp["name"] = s.plan.passes[i].name;
      jp["type"] = s.plan.passes[i].type;
      jp["timed_by"] = ex.timed_by_wall_clock(int(i)) ? "wall clock" : "timestamps";
      jp["pixels_written"] = ps.pixels_written;
      jp["bandwidth_gb_s"] = gb_per_s(ps.bytes_touched, ps.ms.median);
      jp["copy_ratio"] = cp.median > 0 ? ps.ms.median / cp.median : 0.0;
      if (const double fl = pass_floor(s.plan, int(i), ref); fl > 0) jp["floor_copies"] = fl;
      const graph::PlannedPass& p = s.plan.passes[i];
      if (p.step_count > 1)
        for (int k = 0; k < p.step_count; ++k) {
          const size_t st = size_t(p.first_step + k);
          nlohmann::json js = summary_json(summarize(step_ms[st]));
          js["name"] = s.plan.steps[st].name;
          js["timed_by"] = ex.step_timed_by_wall_clock(int(st)) ? "wall clock" : "timestamps";
          if (const double fl = step_floor(s.plan, st, ref); fl > 0) js["floor_copies"] = fl;
          jp["steps"].push_back(js);
        }
      j["passes"].push_back(jp);
    }
    j["frame"] = summary_json(frame);
    j["copy_reference"] = summary_json(cp);
    j["copy_reference"]["size"] = {ref.width, ref.height};
    j["copy_reference"]["format"] = "rgba16f";
    j["copy_reference"]["bandwidth_gb_s"] = gb_per_s(copy_bytes, cp.median);
    j["motion"] = source.moves();
    j["fps"] = source.fps();
    j["recording"] = args.recording;
    j["frames_in_flight"] = nlohmann::json::array();
    for (const ThroughputResult& r : live) {
      nlohmann::json jl = summary_json(r.frame_ms);
      jl["in_flight"] = r.in_flight;
      jl["recording"] = r.recording == graph::Recording::every_frame ? "every-frame" : "when-changed";
      jl["frames_per_second"] = r.fps;
      jl["p99_ms"] = r.frame_ms.p99;
      jl["recorded_share"] = r.recorded;
      j["frames_in_flight"].push_back(jl);
    }
    std::printf("%s\n", json_text(j).c_str());
    return finish_with_validation(0, ctx.validation_errors());
  }
  std::printf("%s on %s, %d frames after %d warm-up\n", printable(s.plan.graph_path).c_str(), ctx.description().c_str(),
              args.frames, args.warmup);
  // floor: the fewest bytes the pass must read and write, as copies of the reference (PassSchema::floor_bytes).
  std::printf("%-16s %-10s %9s %9s %9s %9s %12s %8s %7s %6s\n", "pass", "type", "median", "p95", "min", "max",
              "pixels", "GB/s", "x copy", "floor");
  for (size_t i = 0; i < s.plan.passes.size(); ++i) {
    const PassStats ps = pass_stats(s.plan, int(i), pass_ms[i]);
    std::printf("%-16s %-10s %9.3f %9.3f %9.3f %9.3f %12llu %8.2f %7.2f %s%s\n", s.plan.passes[i].name.c_str(),
                s.plan.passes[i].type.c_str(), ps.ms.median, ps.ms.p95, ps.ms.min, ps.ms.max,
                static_cast<unsigned long long>(ps.pixels_written), gb_per_s(ps.bytes_touched, ps.ms.median),
                cp.median > 0 ? ps.ms.median / cp.median : 0.0, floor_text(pass_floor(s.plan, int(i), ref)).c_str(),
                ex.timed_by_wall_clock(int(i)) ? " (wall)" : "");
    const graph::PlannedPass& p = s.plan.passes[i];
    if (p.step_count > 1)
      for (int k = 0; k < p.step_count; ++k) {
        const size_t st = size_t(p.first_step + k);
        const Summary x = summarize(step_ms[st]);
        std::printf("  %-25s %9.3f %9.3f %9.3f %9.3f %29.2f %s%s\n", s.plan.steps[st].name.c_str(), x.median, x.p95,
                    x.min, x.max, cp.median > 0 ? x.median / cp.median : 0.0, floor_text(step_floor(s.plan, st, ref)).c_str(),
                    ex.step_timed_by_wall_clock(int(st)) ? " (wall)" : "");
      }
  }
  std::printf("%-27s %9.3f %9.3f %9.3f %9.3f   (submit to fence)\n", "frame", frame.median, frame.p95, frame.min,
              frame.max);
  std::printf("%-27s %9.3f %9.3f %9.3f %9.3f %12llu %8.2f   (%s rgba16f, same run)\n", "copy reference", cp.median,
              cp.p95, cp.min, cp.max, static_cast<unsigned long long>(ref.pixels()), gb_per_s(copy_bytes, cp.median),
              extent_string(ref).c_str());
  std::printf("\nframes in flight (%d frames each, alternated in blocks of 10, no per-step timing; frame time is the\n"
              "period between submissions):\n", args.frames);
  std::printf("%-10s %-13s %9s %9s %9s %9s %9s %9s\n", "in flight", "recording", "fps", "median", "p95", "p99", "max",
              "recorded");
  for (const ThroughputResult& r : live)
    std::printf("%-10d %-13s %9.2f %9.3f %9.3f %9.3f %9.3f %8.0f%%\n", r.in_flight,
                r.recording == graph::Recording::every_frame ? "every frame" : "when changed", r.fps, r.frame_ms.median,
                r.frame_ms.p95, r.frame_ms.p99, r.frame_ms.max, 100 * r.recorded);
  for (size_t i = 1; i < live.size(); ++i)
    if (live[i].recording == live[0].recording && live[0].fps > 0)
      std::printf("%d in flight against 1: %.3fx the frames per second\n", live[i].in_flight, live[i].fps / live[0].fps);
  std::printf("times in ms\n");
  return finish_with_validation(0, ctx.validation_errors());
}

}  // namespace vrg::tool
