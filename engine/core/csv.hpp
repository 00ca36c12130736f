// Numeric CSV tables as the path files of live frames use them (`--pose-path`, `--gaze-path`): one record per line,
// comma-separated numbers, `#` comments and blank lines skipped, an optional header line of column names. Every
// problem is reported at FILE:LINE:COL, and all of them are collected before giving up.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.hpp"

namespace vrg {

struct CsvRow {
  int line = 0;
  std::vector<double> values;
};

// `layouts`: the accepted column lists (for example {"t_s", "u", "v"}); every row must have the column count of one
// of them, the same for the whole file, and a header line, when present, must name one of them exactly. Values
// must be finite numbers. Returns the rows in file order; problems go to `diag`.
std::vector<CsvRow> parse_csv_numbers(const std::string& text, const std::string& file,
                                      const std::vector<std::vector<std::string>>& layouts, Diagnostics& diag);

}  // namespace vrg
