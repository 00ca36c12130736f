// foveabench's outputs: the table on stdout, CSV, JSON and the savings-vs-m plot.
#pragma once

#include <string>
#include <vector>

#include "bench_types.hpp"

namespace vrg::fovea {

void print_table(const Options& o, const std::vector<Row>& rows, const std::string& device);
std::string csv(const std::vector<Row>& rows, bool display_step);
std::string json(const Options& o, const std::vector<Row>& rows, const std::string& device);
std::string plot(const Options& o, const std::vector<Row>& rows);  // SVG

// --gaze-path: a summary and every 30th frame on stdout, every frame as CSV, speedup against time as SVG.
void print_gaze_run(const Options& o, double m, const std::vector<GazeFrame>& frames, const std::string& device);
std::string gaze_csv(const std::vector<GazeFrame>& frames);
std::string gaze_plot(const Options& o, double m, const std::vector<GazeFrame>& frames);

}  // namespace vrg::fovea
