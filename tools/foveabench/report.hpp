// foveabench's outputs: the table on stdout, CSV, JSON and the savings-vs-m plot.
#pragma once

#include <string>
#include <vector>

#include "bench_types.hpp"

namespace vrg::fovea {

void print_table(const Options& o, const std::vector<Row>& rows, const std::string& device);
std::string csv(const std::vector<Row>& rows);
std::string json(const Options& o, const std::vector<Row>& rows, const std::string& device);
std::string plot(const Options& o, const std::vector<Row>& rows);  // SVG

}  // namespace vrg::fovea
