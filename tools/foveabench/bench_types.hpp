// What foveabench computes for one value of the acuity slope m: the analytic plan and, when measured, the timings
// and image errors of real layered rendering against a full-resolution render of the same frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "optics/foveation.hpp"

namespace vrg::fovea {

struct Options {
  std::string display = "guenter_1080p_590mm";
  std::vector<double> m_values;
  int layers = 3;
  std::string scheme = "guenter";
  std::optional<std::pair<double, double>> gaze;  // default: the image centre
  std::vector<std::string> sets;                   // applied to both graphs (scene.*, display.*, fov.*)
  bool measure = true;
  int frames = 10, warmup = 2;
  std::string device = "auto";
  std::string csv, json, plot;
  // A moving gaze (the frame loop's gaze path): each frame measured at its own gaze, for one m.
  std::string gaze_path;
  double fps = 60;
  // A display step (`convert`, rgba16f) after each render, the foveated one reading the layers: no composite.
  bool display_step = false;
};

// One frame of a moving-gaze run: its gaze, the full and the layered render's times, and the layered image's
// errors against the full render of the same frame.
struct GazeFrame {
  long long frame = 0;
  double t_s = 0, u = 0.5, v = 0.5;
  double full_ms = 0, foveated_ms = 0;
  double fovea_max_abs = 0;  // inside the frame's inner layer, outside its blend band
  double periphery_psnr_db = 0;
  double analytic = 0;  // the frame's pixel savings: display pixels over the pixels its (clipped) layers render
  double speedup() const { return foveated_ms > 0 ? full_ms / foveated_ms : 0; }
};

struct Measurement {
  double full_ms = 0, foveated_ms = 0, composite_ms = 0;  // medians over the frames
  double fovea_max_abs = 0;                               // inside the inner layer, outside its blend band
  double periphery_psnr_db = 0, periphery_mean_abs = 0;   // outside the inner layer (NaN when there is none)
  std::vector<double> layer_ms;                           // median per layer render, inner first
  // Of which its shading step, when it shades deferred (else 0): the rest, its draw, is its geometry and
  // rasterization, which do not grow with the cost of a pixel.
  std::vector<double> layer_shading_ms;
  std::vector<double> composite_layer_ms;  // median per layer's composite step, inner first (empty: none)
  // Where there is a composite: a plain compute copy of its output, alternated with the frames (median), and the
  // composite over that copy, the median of each frame's ratio (the fixed cost's target: at most 1.2).
  double copy_ms = 0, composite_over_copy = 0;
  double layers_ms = 0;  // median of all layers' renders: the frame without its composite (a pass reading the layers)
  // With a display step: its median time after the full render and after the layers (reading them).
  double full_display_ms = 0, layered_display_ms = 0;
  // The foveate post-process pass on the full-resolution render: its own cost, and its errors against that render.
  double post_ms = 0, post_fovea_max_abs = 0, post_psnr_db = 0, post_mean_abs = 0;
};

struct Row {
  double m = 0;
  optics::FoveationPlan plan;
  std::optional<Measurement> measured;
  double speedup() const { return measured ? measured->full_ms / measured->foveated_ms : 0; }
  // What foveation saves when the consumer reads the layers and the composite is not made.
  double layers_speedup() const { return measured ? measured->full_ms / measured->layers_ms : 0; }
  // With a display step: the whole frame, render and display step.
  double frame_speedup() const {
    return measured ? (measured->full_ms + measured->full_display_ms) / (measured->foveated_ms + measured->layered_display_ms)
                    : 0;
  }
};

}  // namespace vrg::fovea
