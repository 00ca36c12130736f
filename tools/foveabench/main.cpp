// foveabench: the pixel savings of foveated rendering against the acuity slope m, analytic (the layer planner)
// and measured (real layered rendering against a full-resolution render of the same frame, frames alternated).
#include <cmath>
#include <cstdio>
#include <sstream>

#include <CLI/CLI.hpp>

#include "core/diagnostics.hpp"
#include "core/text.hpp"
#include "io/output_batch.hpp"
#include "measure.hpp"
#include "report.hpp"
#include "tool_main.hpp"

using namespace vrg;

namespace {

// Each m is a row, and when measured a render of many frames: far more than any plot needs is an error, not an
// allocation without bound.
constexpr size_t kMaxMValues = 1000;

std::vector<double> parse_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || item.empty()) throw InputError(option + " " + text + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  if (out.size() > kMaxMValues)
    throw InputError(option + " gives " + std::to_string(out.size()) + " values; at most " + std::to_string(kMaxMValues));
  return out;
}

std::vector<double> parse_range(const std::string& text) {
  double a = 0, b = 0, step = 0;
  char c1 = 0, c2 = 0;
  std::stringstream ss(text);
  if (!(ss >> a >> c1 >> b >> c2 >> step) || c1 != ':' || c2 != ':' || !ss.eof())
    throw InputError("--m-range " + text + ": expected FIRST:LAST:STEP, for example 0.005:0.05:0.0025");
  if (step <= 0 || b < a) throw InputError("--m-range " + text + ": needs FIRST <= LAST and STEP > 0");
  const double count = std::floor((b - a) / step + 1e-9) + 1;  // in double: 0:1:1e-300 must not overflow an int
  if (count > double(kMaxMValues))
    throw InputError("--m-range " + text + " gives " + short_number(count) + " values of m; at most " +
                     std::to_string(kMaxMValues) + " (use a larger STEP)");
  std::vector<double> out;
  for (int i = 0; a + i * step <= b + 1e-9 * step; ++i) out.push_back(a + i * step);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"foveabench: pixel savings of foveated rendering against the acuity slope m, analytic and measured."};
  fovea::Options o;
  std::string m_list, m_range = "0.005:0.05:0.0025", gaze;
  bool no_measure = false;
  app.add_option("--display", o.display, "display or headset profile")->capture_default_str();
  app.add_option("--m", m_list, "comma-separated slopes, for example 0.02,0.0275");
  app.add_option("--m-range", m_range, "FIRST:LAST:STEP")->capture_default_str();
  app.add_option("--layers", o.layers, "layers, the fovea included")->check(CLI::Range(1, 4))->capture_default_str();
  app.add_option("--scheme", o.scheme, "guenter or fixed_split")->check(CLI::IsMember({"guenter", "fixed_split"}))
      ->capture_default_str();
  app.add_option("--gaze", gaze, "gaze point X,Y in pixels (default: the image centre)");
  app.add_option("--set", o.sets, "override: scene.KEY=V (for example scene.shading_cost=8), display.KEY=V, fov.PARAM=V")
      ->type_name("K=V");
  app.add_flag("--no-measure", no_measure, "analytic figures only (no rendering)");
  app.add_option("--frames", o.frames, "measured frames per m")->check(CLI::Range(1, 10000))->capture_default_str();
  app.add_option("--warmup", o.warmup, "untimed frames first")->check(CLI::Range(0, 1000))->capture_default_str();
  app.add_option("--device", o.device, "auto, cpu, gpu or a device index")->capture_default_str();
  app.add_option("--csv", o.csv, "write the table as CSV");
  app.add_option("--json", o.json, "write the table as JSON");
  app.add_option("--plot", o.plot, "write the savings-vs-m curves as SVG (with --gaze-path: speedup against time)");
  app.add_option("--gaze-path", o.gaze_path,
                 "a moving gaze, a CSV of t_s,u,v (as vrgraph run takes): each of --frames frames measured at its own "
                 "gaze, for one m; --csv then has every frame")
      ->type_name("FILE");
  app.add_flag("--display-step", o.display_step,
               "after each render a display step (convert to rgba16f), the foveated one reading the layers: no "
               "composite is made (docs/foveation.md)");
  app.add_option("--fps", o.fps, "with --gaze-path: frame i is at i / fps seconds")->check(tool::finite_range(0.001, 10000.0))
      ->capture_default_str();
  if (const auto done = tool::parse_command_line(app, argc, argv, "foveabench")) return *done;
  return tool::run_reporting_errors("foveabench", [&] {
    o.measure = !no_measure;
    io::check_distinct_outputs({{"--csv", o.csv}, {"--json", o.json}, {"--plot", o.plot}});
    o.m_values = m_list.empty() ? parse_range(m_range) : parse_list("--m", m_list);
    for (double m : o.m_values)
      if (!(m >= 0) || !std::isfinite(m)) throw InputError("m must be a finite number >= 0, got " + short_number(m));
    if (!gaze.empty()) {
      const std::vector<double> g = parse_list("--gaze", gaze);
      if (g.size() != 2) throw InputError("--gaze " + gaze + ": expected X,Y");
      o.gaze = std::pair{g[0], g[1]};
    }
    if (!o.gaze_path.empty()) {
      if (o.m_values.size() != 1 || m_list.empty()) throw InputError("--gaze-path measures one m: give --m M");
      if (o.gaze) throw InputError("--gaze and --gaze-path both set the gaze: give one");
      if (!o.measure) throw InputError("--gaze-path measures frames; it cannot be used with --no-measure");
      if (!o.json.empty()) throw InputError("--gaze-path writes --csv and --plot, not --json");
    }
    std::optional<gpu::Context> ctx;
    std::string device;
    if (o.measure) {
      ctx.emplace(gpu::ContextOptions{o.device, false});
      device = ctx->description();
      std::fprintf(stderr, "device: %s\n", device.c_str());
    }
    io::OutputBatch files;  // written together or not at all
    if (!o.gaze_path.empty()) {
      const std::vector<fovea::GazeFrame> frames = fovea::measure_moving_gaze(*ctx, o, o.m_values[0]);
      fovea::print_gaze_run(o, o.m_values[0], frames, device);
      if (!o.csv.empty()) files.add(o.csv, fovea::gaze_csv(frames));
      if (!o.plot.empty()) files.add(o.plot, fovea::gaze_plot(o, o.m_values[0], frames));
    } else {
      std::vector<fovea::Row> rows;
      for (size_t i = 0; i < o.m_values.size(); ++i) {
        fovea::Row r;
        r.m = o.m_values[i];
        r.plan = fovea::plan_for(o, r.m);
        if (o.measure) {
          std::fprintf(stderr, "m = %g (%zu/%zu)\n", r.m, i + 1, o.m_values.size());
          r.measured = fovea::measure(*ctx, o, r.m, r.plan);
        }
        rows.push_back(std::move(r));
      }
      fovea::print_table(o, rows, device);
      if (!o.csv.empty()) files.add(o.csv, fovea::csv(rows, o.display_step));
      if (!o.json.empty()) files.add(o.json, fovea::json(o, rows, device));
      if (!o.plot.empty()) files.add(o.plot, fovea::plot(o, rows));
    }
    files.commit();
    if (ctx && ctx->validation_errors() > 0) {
      std::fprintf(stderr, "foveabench: error: %d Vulkan validation errors\n", ctx->validation_errors());
      return 1;
    }
    return 0;
  });
}
