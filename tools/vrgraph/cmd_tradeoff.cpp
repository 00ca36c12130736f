// `vrgraph tradeoff`: the speed/accuracy trade of one pass's quality knobs. The graph runs once per setting (each a
// list of --set overrides of the pass), and each is timed (median of the pass over --frames) and compared with the
// reference setting's output: max abs, mean abs and PSNR over the first graph output, on values clamped to [0, 1].
#include <algorithm>
#include <cmath>
#include <cstdio>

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
  std::string setting;
  double ms = 0, max_abs = 0, mean_abs = 0, psnr_db = 0;
};

// "samples=spiral,taps=16" -> {"PASS.samples=spiral", "PASS.taps=16"}; a comma inside brackets belongs to a
// sequence value ("gaze=[400,250]").
std::vector<std::string> overrides(const std::string& pass, const std::string& setting) {
  std::vector<std::string> out;
  std::string kv;
  int depth = 0;
  for (char c : setting + ",") {
    depth += c == '[' ? 1 : c == ']' ? -1 : 0;
    if (c == ',' && depth <= 0) {
      if (!kv.empty()) out.push_back(pass + "." + kv);
      kv.clear();
    } else {
      kv += c;
    }
  }
  return out;
}

io::ImageF run_setting(gpu::Context& ctx, const TradeoffArgs& a, const std::string& setting, double& ms) {
  std::vector<std::string> sets = a.graph.sets;
  for (const std::string& s : overrides(a.pass, setting)) sets.push_back(s);
  GraphArgs g = a.graph;
  g.sets = sets;
  GraphSession s = open_graph(g, true);
  fill_missing_inputs(s);
  const int pass = s.plan.find_pass(a.pass);
  if (pass < 0) throw InputError("the graph has no pass named '" + a.pass + "' to trade off (or it was culled)");
  graph::Executor ex(ctx, s.plan);
  ex.upload_inputs(s.input_images);
  std::vector<double> times;
  for (int f = 0; f < a.warmup + a.frames; ++f) {
    const graph::FrameTiming t = ex.run_frame();
    if (f >= a.warmup) times.push_back(t.pass_ms[size_t(pass)]);
  }
  ms = summarize(times).median;
  return ex.read_output(s.plan.outputs.front());
}

}  // namespace

int cmd_tradeoff(const TradeoffArgs& a) {
  io::check_distinct_outputs({{"--csv", a.csv}, {"--plot", a.plot}});
  gpu::Context ctx({a.device, false});
  std::fprintf(stderr, "device: %s\n", ctx.description().c_str());
  double ref_ms = 0;
  std::fprintf(stderr, "reference: %s\n", printable(a.reference).c_str());
  const io::ImageF ref = run_setting(ctx, a, a.reference, ref_ms);
  std::vector<Result> rows{{a.reference + " (reference)", ref_ms, 0, 0, INFINITY}};
  for (const std::string& setting : a.settings) {
    std::fprintf(stderr, "setting: %s\n", printable(setting).c_str());
    Result r{setting};
    const io::ImageF img = run_setting(ctx, a, setting, r.ms);
    if (!(img.extent() == ref.extent()) || img.channels != ref.channels)
      throw InputError("setting '" + setting + "' changes the output's size or channels; it cannot be compared");
    const io::ImageError e = io::image_error(img, ref);
    r.max_abs = e.max_abs, r.mean_abs = e.mean_abs, r.psnr_db = e.psnr_db;
    rows.push_back(r);
  }
  std::printf("%s, pass '%s', %d frames, on %s\n", printable(a.graph.graph).c_str(), printable(a.pass).c_str(), a.frames,
              ctx.description().c_str());
  std::printf("%-44s %10s %8s %10s %10s %9s\n", "setting", "ms", "x ref", "max abs", "mean abs", "PSNR dB");
  std::string csv = "setting,ms,time_ratio,max_abs,mean_abs,psnr_db\n";
  io::Plot plot{"Error against time: pass '" + a.pass + "'", "time (ms)", "mean abs error", true, {}};
  io::PlotSeries series{"settings", {}, {}, false};
  for (const Result& r : rows) {
    std::printf("%-44s %10.3f %8.3f %10.3g %10.3g %9.2f\n", printable(r.setting).c_str(), r.ms, r.ms / ref_ms, r.max_abs,
                r.mean_abs, r.psnr_db);
    csv += "\"" + r.setting + "\"," + fixed(r.ms, 3) + "," + fixed(r.ms / ref_ms, 4) + "," + fixed(r.max_abs, 6) + "," +
           fixed(r.mean_abs, 7) + "," + (std::isinf(r.psnr_db) ? std::string("inf") : fixed(r.psnr_db, 3)) + "\n";
    if (r.mean_abs > 0) {
      series.x.push_back(r.ms);
      series.y.push_back(r.mean_abs);
    }
  }
  plot.series.push_back(series);
  io::OutputBatch files;  // written together or not at all
  if (!a.csv.empty()) files.add(a.csv, csv);
  if (!a.plot.empty()) files.add(a.plot, io::plot_svg(plot));
  files.commit();
  return finish_with_validation(0, ctx.validation_errors());
}

}  // namespace vrg::tool
