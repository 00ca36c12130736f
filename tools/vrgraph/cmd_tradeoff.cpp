// `vrgraph tradeoff`: the speed/accuracy trade of one pass's quality knobs. The graph runs once per setting (each a
// list of --set overrides of the pass), and each is timed (median of the pass over --frames, the settings' frames
// alternated) and compared with the reference setting's output: max abs, mean abs and PSNR over the first graph
// output, on values clamped to [0, 1].
// --sweep repeats all of it at each value of one more parameter (the DoF's pupil: docs/dof.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "commands.hpp"
#include "core/stats.hpp"
#include "core/text.hpp"
#include "gpu/context.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "core/printable.hpp"
#include "io/output_batch.hpp"
#include "io/image_error.hpp"
#include "io/svg_plot.hpp"
#include "passes/builtin.hpp"

namespace vrg::tool {
namespace {

struct Result {
  std::string sweep;  // the swept parameter's value ("" without --sweep)
  std::string setting;
  double ms = 0, ref_ms = 0, max_abs = 0, mean_abs = 0, psnr_db = 0;
};

// Splits at the commas outside brackets: "samples=spiral,gaze=[400,250]" -> {"samples=spiral", "gaze=[400,250]"}.
std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  int depth = 0;
  for (char c : text + ",") {
    depth += c == '[' ? 1 : c == ']' ? -1 : 0;
    if (c == ',' && depth <= 0) {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  return out;
}

// "samples=spiral,taps=16" -> {"PASS.samples=spiral", "PASS.taps=16"}.
std::vector<std::string> overrides(const std::string& pass, const std::string& setting) {
  std::vector<std::string> out;
  for (const std::string& kv : split_top_level(setting)) out.push_back(pass + "." + kv);
  return out;
}

std::string key_of(const std::string& kv) { return kv.substr(0, kv.find('=')); }

struct Sweep {
  std::string key;                  // "" without --sweep
  std::vector<std::string> values;  // {""} without --sweep
  std::string setting(size_t i) const { return key.empty() ? "" : key + "=" + values[i]; }
};

Sweep parse_sweep(const TradeoffArgs& a) {
  if (a.sweep.empty()) return {"", {""}};
  const size_t eq = a.sweep.find('=');
  Sweep s;
  if (eq != std::string::npos) s = {a.sweep.substr(0, eq), split_top_level(a.sweep.substr(eq + 1))};
  if (s.key.empty() || s.values.empty())
    throw InputError("--sweep '" + a.sweep + "' is not K=V1,V2,... (for example pupil_mm=2,4,8,12)");
  std::vector<std::string> settings = a.settings;
  settings.push_back(a.reference);
  for (const std::string& setting : settings)
    for (const std::string& kv : split_top_level(setting))
      if (key_of(kv) == s.key)
        throw InputError("--sweep varies '" + s.key + "', which setting '" + setting + "' also sets");
  for (const std::string& set : a.graph.sets)
    if (key_of(set) == a.pass + "." + s.key)
      throw InputError("--sweep varies '" + s.key + "', which --set " + set + " also sets");
  return s;
}

// One setting of the pass, plus the sweep's value, compiled and ready to run.
struct SettingRun {
  std::string setting;
  std::unique_ptr<GraphSession> session;  // the executor keeps a reference to its plan
  std::unique_ptr<graph::Executor> ex;
  int pass = -1;
  std::vector<double> times;
};

SettingRun prepare(gpu::Context& ctx, const TradeoffArgs& a, const std::string& setting, const std::string& swept) {
  GraphArgs g = a.graph;
  for (const std::string& s : overrides(a.pass, swept + "," + setting)) g.sets.push_back(s);
  SettingRun run{setting, std::make_unique<GraphSession>(open_graph(g, true))};
  fill_missing_inputs(*run.session);
  run.pass = run.session->plan.find_pass(a.pass);
  if (run.pass < 0) throw InputError("the graph has no pass named '" + a.pass + "' to trade off (or it was culled)");
  run.ex = std::make_unique<graph::Executor>(ctx, run.session->plan);
  run.ex->upload_inputs(run.session->input_images);
  return run;
}

// The reference and every setting at one value of the sweep, their frames alternated (setting after setting,
// frame by frame) so that the machine's drift during the run affects them alike: each one's median time of the pass
// and its error against the reference.
std::vector<Result> measure(gpu::Context& ctx, const TradeoffArgs& a, const Sweep& sweep, size_t at) {
  const std::string swept = sweep.setting(at), prefix = swept.empty() ? "" : swept + ": ";
  std::vector<SettingRun> runs;
  std::fprintf(stderr, "%sreference: %s\n", printable(prefix).c_str(), printable(a.reference).c_str());
  runs.push_back(prepare(ctx, a, a.reference, swept));
  for (const std::string& setting : a.settings) {
    std::fprintf(stderr, "%ssetting: %s\n", printable(prefix).c_str(), printable(setting).c_str());
    runs.push_back(prepare(ctx, a, setting, swept));
  }
  for (int f = 0; f < a.warmup + a.frames; ++f)
    for (SettingRun& run : runs) {
      const graph::FrameTiming t = run.ex->run_frame();
      if (f >= a.warmup) run.times.push_back(t.pass_ms[size_t(run.pass)]);
    }
  const io::ImageF ref = runs.front().ex->read_output(runs.front().session->plan.outputs.front());
  const double ref_ms = summarize(runs.front().times).median;
  std::vector<Result> rows{{sweep.values[at], a.reference + " (reference)", ref_ms, ref_ms, 0, 0, INFINITY}};
  for (size_t k = 1; k < runs.size(); ++k) {
    const io::ImageF img = runs[k].ex->read_output(runs[k].session->plan.outputs.front());
    if (!(img.extent() == ref.extent()) || img.channels != ref.channels)
      throw InputError("setting '" + runs[k].setting + "' changes the output's size or channels; it cannot be compared");
    const io::ImageError e = io::image_error(img, ref);
    rows.push_back({sweep.values[at], runs[k].setting, summarize(runs[k].times).median, ref_ms, e.max_abs, e.mean_abs,
                    e.psnr_db});
  }
  return rows;
}

// Without a sweep: mean error against time, one point per setting. With one: time against the swept value, a line
// per setting (a value that is not a number is placed by its index).
io::Plot make_plot(const TradeoffArgs& a, const Sweep& sweep, const std::vector<Result>& rows) {
  if (sweep.key.empty()) {
    io::Plot plot{"Error against time: pass '" + a.pass + "'", "time (ms)", "mean abs error", true, {}};
    io::PlotSeries series{"settings", {}, {}, false};
    for (const Result& r : rows)
      if (r.mean_abs > 0) series.x.push_back(r.ms), series.y.push_back(r.mean_abs);
    plot.series.push_back(series);
    return plot;
  }
  io::Plot plot{"Time against " + sweep.key + ": pass '" + a.pass + "'", sweep.key, "time (ms)", true, {}};
  const size_t per_value = a.settings.size() + 1;
  for (size_t k = 0; k < per_value; ++k) {
    io::PlotSeries series{rows[k].setting, {}, {}, k == 0};
    for (size_t v = 0; v < sweep.values.size(); ++v) {
      char* end = nullptr;
      const double x = std::strtod(sweep.values[v].c_str(), &end);
      series.x.push_back(end && *end == '\0' && std::isfinite(x) ? x : double(v));
      series.y.push_back(rows[v * per_value + k].ms);
    }
    plot.series.push_back(series);
  }
  return plot;
}

}  // namespace

int cmd_tradeoff(const TradeoffArgs& a) {
  io::check_distinct_outputs({{"--csv", a.csv}, {"--plot", a.plot}});
  const Sweep sweep = parse_sweep(a);
  gpu::Context ctx({a.device, false});
  std::fprintf(stderr, "device: %s\n", ctx.description().c_str());
  std::vector<Result> rows;
  for (size_t v = 0; v < sweep.values.size(); ++v) {
    const std::vector<Result> at = measure(ctx, a, sweep, v);
    rows.insert(rows.end(), at.begin(), at.end());
  }
  std::printf("%s, pass '%s', %d frames, on %s\n", printable(a.graph.graph).c_str(), printable(a.pass).c_str(), a.frames,
              ctx.description().c_str());
  const std::string key = printable(sweep.key);
  const int key_width = key.empty() ? 0 : int(std::max<size_t>(key.size(), 6)) + 2;
  std::printf("%-*s%-44s %10s %8s %10s %10s %9s\n", key_width, key.c_str(), "setting", "ms", "x ref", "max abs",
              "mean abs", "PSNR dB");
  std::string csv = (key.empty() ? "" : csv_quoted(sweep.key) + ",") + "setting,ms,time_ratio,max_abs,mean_abs,psnr_db\n";
  for (const Result& r : rows) {
    std::printf("%-*s%-44s %10.3f %8.3f %10.3g %10.3g %9.2f\n", key_width, printable(r.sweep).c_str(),
                printable(r.setting).c_str(), r.ms, r.ms / r.ref_ms, r.max_abs, r.mean_abs, r.psnr_db);
    csv += (key.empty() ? "" : csv_quoted(r.sweep) + ",") + csv_quoted(r.setting) + "," + fixed(r.ms, 3) + "," +
           fixed(r.ms / r.ref_ms, 4) + "," + fixed(r.max_abs, 6) + "," + fixed(r.mean_abs, 7) + "," +
           (std::isinf(r.psnr_db) ? std::string("inf") : fixed(r.psnr_db, 3)) + "\n";
  }
  io::OutputBatch files;  // written together or not at all
  if (!a.csv.empty()) files.add(a.csv, csv);
  if (!a.plot.empty()) files.add(a.plot, io::plot_svg(make_plot(a, sweep, rows)));
  files.commit();
  return finish_with_validation(0, ctx.validation_errors());
}

}  // namespace vrg::tool
