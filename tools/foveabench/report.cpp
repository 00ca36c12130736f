#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/printable.hpp"
#include "core/stats.hpp"
#include "core/text.hpp"
#include "core/json_text.hpp"
#include "io/svg_plot.hpp"

namespace vrg::fovea {
namespace {

std::string list(const std::vector<double>& v, int decimals) {
  std::vector<std::string> parts;
  for (double x : v) parts.push_back(std::isinf(x) ? "inf" : fixed(x, decimals));
  return join(parts, "/");
}

std::vector<double> factors(const Row& r) {
  std::vector<double> out;
  for (const auto& l : r.plan.layers) out.push_back(l.sampling_factor);
  return out;
}

std::vector<double> bounds(const Row& r) {
  std::vector<double> out;
  for (const auto& l : r.plan.layers) out.push_back(l.eccentricity_deg);
  return out;
}

std::string sizes(const Row& r, bool render) {
  std::vector<std::string> out;
  for (const auto& l : r.plan.layers)
    out.push_back(render ? extent_string(l.render_px) : std::to_string(l.x1 - l.x0) + "x" + std::to_string(l.y1 - l.y0));
  return join(out, "/");
}

// A printf cell; "-" where there is nothing to measure (NaN: no periphery when the fovea covers the image).
std::string cell(const char* format, double v, const char* nothing = "-") {
  if (std::isnan(v)) return nothing;
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

void print_table(const Options& o, const std::vector<Row>& rows, const std::string& device) {
  std::printf("foveabench: %s, %d layers (%s), %s\n", o.display.c_str(), o.layers, o.scheme.c_str(),
              o.measure ? ("measured on " + device + ", medians of " + std::to_string(o.frames) + " frames").c_str()
                        : "analytic only");
  std::printf("%-8s %-16s %-18s %-24s %-22s %8s", "m", "factors", "bounds (deg)", "squares (px)", "render (px)",
              "savings");
  if (o.measure)
    std::printf(" %9s %9s %6s %8s %7s %9s %8s %9s | %8s %9s %8s | %-20s %-20s %8s %-18s %9s | %9s %8s %7s",
                "full ms", "fov ms", "comp%", "speedup", "meas/an", "fovea max", "PSNR dB", "mean abs", "post ms",
                "fovea max", "PSNR dB", "layer draws ms", "of which shading", "comp ms", "comp per layer",
                "comp/copy", "layers ms", "speedup", "meas/an");
  if (o.measure && o.display_step) std::printf(" | %9s %9s %8s", "show ms", "fov show", "frame x");
  std::printf("\n");
  for (const Row& r : rows) {
    // m in significant digits: a fixed 4 decimals would print a small m such as 1e-6 as 0.0000.
    std::printf("%-8s %-16s %-18s %-24s %-22s %8.2f", short_number(r.m, 4).c_str(), list(factors(r), 2).c_str(), list(bounds(r), 1).c_str(),
                sizes(r, false).c_str(), sizes(r, true).c_str(), r.plan.savings);
    if (r.measured) {
      const Measurement& x = *r.measured;
      std::printf(" %9.2f %9.2f %6.1f %8.2f %7.2f %9s %8s %9s", x.full_ms, x.foveated_ms,
                  100 * x.composite_ms / x.foveated_ms, r.speedup(), r.speedup() / r.plan.savings,
                  cell("%.2g", x.fovea_max_abs).c_str(), cell("%.2f", x.periphery_psnr_db).c_str(),
                  cell("%.2g", x.periphery_mean_abs).c_str());
      std::printf(" | %8.2f %9s %8s", x.post_ms, cell("%.2g", x.post_fovea_max_abs).c_str(),
                  cell("%.2f", x.post_psnr_db).c_str());
      // Where the layered frame's time goes: each layer, inner first (of which its deferred shading), and the
      // composite of all of them, and against a same-run copy of its output.
      std::printf(" | %-20s %-20s %8.2f %-18s %9s", list(x.layer_ms, 1).c_str(), list(x.layer_shading_ms, 1).c_str(),
                  x.composite_ms, x.composite_layer_ms.empty() ? "-" : list(x.composite_layer_ms, 2).c_str(),
                  x.copy_ms > 0 ? fixed(x.composite_over_copy, 2).c_str() : "-");
      // The layers alone: the frame when its consumer reads them and no composite is made.
      std::printf(" | %9.2f %8.2f %7.2f", x.layers_ms, r.layers_speedup(), r.layers_speedup() / r.plan.savings);
      // The display step after each render, and the whole frame's speedup with it.
      if (o.display_step)
        std::printf(" | %9.2f %9.2f %8.2f", x.full_display_ms, x.layered_display_ms, r.frame_speedup());
    }
    std::printf("\n");
  }
}

std::string csv(const std::vector<Row>& rows, bool display_step) {
  std::string out = "m,layers,sampling_factors,bounds_deg,squares_px,render_px,analytic_savings,full_ms,foveated_ms,"
                    "composite_ms,measured_speedup,measured_over_analytic,fovea_max_abs,periphery_psnr_db,"
                    "periphery_mean_abs,post_ms,post_fovea_max_abs,post_periphery_psnr_db,post_periphery_mean_abs,"
                    "layers_ms,layers_speedup,layers_over_analytic,full_display_ms,layered_display_ms,frame_speedup,"
                    "copy_ms,composite_over_copy,composite_layer_ms,layer_shading_ms,layer_draw_ms\n";
  for (const Row& r : rows) {
    out += short_number(r.m, 9) + "," + std::to_string(r.plan.layers.size()) + "," + list(factors(r), 3) + "," +
           list(bounds(r), 3) + "," + sizes(r, false) + "," + sizes(r, true) + "," + fixed(r.plan.savings, 4);
    if (r.measured) {
      const Measurement& x = *r.measured;
      out += "," + fixed(x.full_ms, 3) + "," + fixed(x.foveated_ms, 3) + "," + fixed(x.composite_ms, 3) + "," +
             fixed(r.speedup(), 4) + "," + fixed(r.speedup() / r.plan.savings, 4) + "," + cell("%.6f", x.fovea_max_abs, "") +
             "," + cell("%.3f", x.periphery_psnr_db, "") + "," + cell("%.6f", x.periphery_mean_abs, "") + "," +
             fixed(x.post_ms, 3) + "," + cell("%.6f", x.post_fovea_max_abs, "") + "," + cell("%.3f", x.post_psnr_db, "") + "," +
             cell("%.6f", x.post_mean_abs, "") + "," + fixed(x.layers_ms, 3) + "," + fixed(r.layers_speedup(), 4) + "," +
             fixed(r.layers_speedup() / r.plan.savings, 4) + "," +
             (display_step ? fixed(x.full_display_ms, 3) + "," + fixed(x.layered_display_ms, 3) + "," +
                                 fixed(r.frame_speedup(), 4)
                           : std::string(",,")) +
             "," + (x.copy_ms > 0 ? fixed(x.copy_ms, 3) + "," + fixed(x.composite_over_copy, 4) : std::string(",")) +
             "," + list(x.composite_layer_ms, 3) + "," + list(x.layer_shading_ms, 3) + "," + list(x.layer_ms, 3);
    } else {
      out += ",,,,,,,,,,,,,,,,,,,,,,,";
    }
    out += "\n";
  }
  return out;
}

std::string json(const Options& o, const std::vector<Row>& rows, const std::string& device) {
  nlohmann::json j;
  j["display"] = o.display;
  j["layers"] = o.layers;
  j["scheme"] = o.scheme;
  j["device"] = o.measure ? device : "";
  j["frames"] = o.frames;
  j["rows"] = nlohmann::json::array();
  for (const Row& r : rows) {
    nlohmann::json jr{{"m", r.m}, {"analytic_savings", r.plan.savings}, {"rendered_pixels", r.plan.rendered_pixels},
                      {"display_pixels", r.plan.display_pixels}};
    for (const auto& l : r.plan.layers)
      jr["layers"].push_back({{"sampling_factor", l.sampling_factor},
                              {"eccentricity_deg", std::isinf(l.eccentricity_deg) ? nlohmann::json(nullptr)
                                                                                  : nlohmann::json(l.eccentricity_deg)},
                              {"square_px", {l.x0, l.y0, l.x1, l.y1}},
                              {"render_px", {l.render_px.width, l.render_px.height}}});
    if (r.measured) {
      const Measurement& x = *r.measured;
      jr["measured"] = {{"full_ms", x.full_ms}, {"foveated_ms", x.foveated_ms}, {"composite_ms", x.composite_ms},
                        {"layer_ms", x.layer_ms}, {"layer_shading_ms", x.layer_shading_ms},
                        {"composite_layer_ms", x.composite_layer_ms}, {"speedup", r.speedup()},
                        {"copy_ms", x.copy_ms > 0 ? nlohmann::json(x.copy_ms) : nlohmann::json(nullptr)},
                        {"composite_over_copy",
                         x.copy_ms > 0 ? nlohmann::json(x.composite_over_copy) : nlohmann::json(nullptr)},
                        {"layers_ms", x.layers_ms}, {"layers_speedup", r.layers_speedup()},
                        {"measured_over_analytic", r.speedup() / r.plan.savings}, {"fovea_max_abs", x.fovea_max_abs},
                        {"periphery_psnr_db", std::isfinite(x.periphery_psnr_db) ? nlohmann::json(x.periphery_psnr_db)
                                                                                 : nlohmann::json(nullptr)},
                        {"periphery_mean_abs", std::isfinite(x.periphery_mean_abs) ? nlohmann::json(x.periphery_mean_abs)
                                                                                   : nlohmann::json(nullptr)}};
      if (o.display_step)
        jr["display_step"] = {{"full_ms", x.full_display_ms}, {"layered_ms", x.layered_display_ms},
                              {"frame_speedup", r.frame_speedup()}};
      jr["post_process"] = {{"ms", x.post_ms}, {"fovea_max_abs", x.post_fovea_max_abs},
                            {"periphery_psnr_db", std::isfinite(x.post_psnr_db) ? nlohmann::json(x.post_psnr_db)
                                                                                : nlohmann::json(nullptr)},
                            {"periphery_mean_abs", std::isfinite(x.post_mean_abs) ? nlohmann::json(x.post_mean_abs)
                                                                                  : nlohmann::json(nullptr)}};
    }
    j["rows"].push_back(jr);
  }
  return json_text(j) + "\n";
}

std::string plot(const Options& o, const std::vector<Row>& rows) {
  io::Plot p;
  p.title = "Foveation savings against the acuity slope m (" + o.display + ", " + std::to_string(o.layers) + " layers)";
  p.x_label = "m (MAR slope, degrees per cycle per degree)";
  p.y_label = "savings (x)";
  p.log_y = true;
  io::PlotSeries analytic{"analytic pixel savings", {}, {}, false}, measured{"measured speedup", {}, {}, true};
  for (const Row& r : rows) {
    analytic.x.push_back(r.m);
    analytic.y.push_back(r.plan.savings);
    if (r.measured) {
      measured.x.push_back(r.m);
      measured.y.push_back(r.speedup());
    }
  }
  p.series.push_back(analytic);
  if (!measured.x.empty()) p.series.push_back(measured);
  return io::plot_svg(p);
}

void print_gaze_run(const Options& o, double m, const std::vector<GazeFrame>& frames, const std::string& device) {
  std::vector<double> speedup, analytic, ratio;
  int identical = 0, uncompared = 0;
  double worst = 0;
  for (const GazeFrame& f : frames) {
    speedup.push_back(f.speedup());
    analytic.push_back(f.analytic);
    ratio.push_back(f.analytic > 0 ? f.speedup() / f.analytic : 0);
    identical += f.fovea_max_abs == 0;
    uncompared += std::isnan(f.fovea_max_abs);
    if (!std::isnan(f.fovea_max_abs)) worst = std::max(worst, f.fovea_max_abs);
  }
  const Summary s = summarize(speedup), a = summarize(analytic), r = summarize(ratio);
  std::printf("foveabench: %s, m = %g, %d layers (%s), gaze from %s at %g fps, measured on %s\n", o.display.c_str(), m,
              o.layers, o.scheme.c_str(), printable(o.gaze_path).c_str(), o.fps, device.c_str());
  std::printf("%-7s %8s %7s %7s %10s %10s %8s %9s %10s %9s\n", "frame", "t (s)", "u", "v", "full ms", "fov ms",
              "speedup", "analytic", "fovea max", "PSNR dB");
  for (size_t i = 0; i < frames.size(); ++i) {
    if (i % 30 != 0 && i + 1 != frames.size()) continue;
    const GazeFrame& f = frames[i];
    std::printf("%-7lld %8.3f %7.3f %7.3f %10.2f %10.2f %8.2f %9.2f %10s %9s\n", f.frame, f.t_s, f.u, f.v, f.full_ms,
                f.foveated_ms, f.speedup(), f.analytic, cell("%.3g", f.fovea_max_abs).c_str(),
                cell("%.2f", f.periphery_psnr_db).c_str());
  }
  std::printf("%zu frames: speedup median %.2f (%.2f to %.2f), analytic median %.2f, measured / analytic median %.2f\n",
              frames.size(), s.median, s.min, s.max, a.median, r.median);
  std::printf("fovea identical to the full render in %d of %zu frames (largest difference %.3g)", identical,
              frames.size(), worst);
  // A fovea no wider than its two blend bands leaves no pixel to compare, which is not "identical".
  if (uncompared) std::printf("; in %d the fovea is all blend band, with no pixel to compare", uncompared);
  std::printf("\n");
}

std::string gaze_csv(const std::vector<GazeFrame>& frames) {
  std::string out = "frame,t_s,u,v,full_ms,foveated_ms,speedup,analytic_savings,fovea_max_abs,periphery_psnr_db\n";
  for (const GazeFrame& f : frames)
    out += std::to_string(f.frame) + "," + fixed(f.t_s, 4) + "," + fixed(f.u, 4) + "," + fixed(f.v, 4) + "," +
           fixed(f.full_ms, 3) + "," + fixed(f.foveated_ms, 3) + "," + fixed(f.speedup(), 4) + "," + fixed(f.analytic, 4) +
           "," + cell("%.6f", f.fovea_max_abs, "") + "," + cell("%.3f", f.periphery_psnr_db, "") + "\n";
  return out;
}

std::string gaze_plot(const Options& o, double m, const std::vector<GazeFrame>& frames) {
  io::Plot p;
  p.title = "Foveation with a moving gaze (" + o.display + ", m = " + short_number(m) + ")";
  p.x_label = "time (s)";
  p.y_label = "savings (x)";
  io::PlotSeries analytic{"analytic pixel savings", {}, {}, false}, measured{"measured speedup", {}, {}, true};
  for (const GazeFrame& f : frames) {
    analytic.x.push_back(f.t_s);
    analytic.y.push_back(f.analytic);
    measured.x.push_back(f.t_s);
    measured.y.push_back(f.speedup());
  }
  p.series = {analytic, measured};
  return io::plot_svg(p);
}

}  // namespace vrg::fovea
