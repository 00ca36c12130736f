// Line plots as SVG, for benchmark tools (foveabench's savings-vs-m curves). Written atomically.
#pragma once

#include <string>
#include <vector>

namespace vrg::io {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // points with a non-finite y are skipped (a gap)
  bool dashed = false;
};

struct Plot {
  std::string title, x_label, y_label;
  bool log_y = false;
  std::vector<PlotSeries> series;
};

std::string plot_svg(const Plot& plot);
void write_plot_svg(const std::string& path, const Plot& plot);

}  // namespace vrg::io
