#include "core/csv.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/printable.hpp"
#include "core/text.hpp"

namespace vrg {
namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

struct Field {
  std::string text;
  int col;  // 1-based
};

std::vector<Field> split_fields(const std::string& line) {
  std::vector<Field> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    size_t lead = 0;
    while (lead < raw.size() && std::isspace(static_cast<unsigned char>(raw[lead]))) ++lead;
    out.push_back({trim(raw), int(start + lead) + 1});
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string layout_text(const std::vector<std::string>& columns) { return join(columns, ","); }

std::string layouts_text(const std::vector<std::vector<std::string>>& layouts) {
  std::vector<std::string> parts;
  for (const auto& l : layouts) parts.push_back("'" + layout_text(l) + "'");
  return join(parts, " or ");
}

}  // namespace

std::vector<CsvRow> parse_csv_numbers(const std::string& text, const std::string& file,
                                      const std::vector<std::vector<std::string>>& layouts, Diagnostics& diag) {
  std::vector<CsvRow> rows;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  size_t columns = 0;  // fixed by the header or the first row
  bool seen_record = false;
  // Every error up to a limit: a broken file of millions of lines is not reported line by line (nor held in memory).
  constexpr int kMaxErrors = 20;
  int errors = 0;
  auto error = [&](SourceLoc loc, std::string message) {
    diag.error(loc, std::move(message));
    if (++errors == kMaxErrors) diag.note({file, loc.line, 0}, "too many errors; the rest of the file is not checked");
  };
  while (errors < kMaxErrors && std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<Field> fields = split_fields(raw);
    const bool header = !seen_record && (std::isalpha(static_cast<unsigned char>(line[0])) || line[0] == '_');
    seen_record = true;
    if (header) {
      std::vector<std::string> names;
      for (const Field& f : fields) names.push_back(f.text);
      bool known = false;
      for (const auto& l : layouts) known |= l == names;
      if (!known) {
        diag.error({file, line_no, 1}, "header '" + printable(layout_text(names)) + "' is not " + layouts_text(layouts));
        return {};
      }
      columns = names.size();
      continue;
    }
    if (columns == 0) {
      for (const auto& l : layouts)
        if (l.size() == fields.size()) columns = l.size();
      if (columns == 0) {
        diag.error({file, line_no, 1}, std::to_string(fields.size()) + " columns, expected " + layouts_text(layouts));
        return {};
      }
    }
    if (fields.size() != columns) {
      error({file, line_no, 1}, std::to_string(fields.size()) + " columns where the file has " + std::to_string(columns));
      continue;
    }
    CsvRow row{line_no, {}};
    bool ok = true;
    for (const Field& f : fields) {
      double v = 0;
      const char* end = f.text.data() + f.text.size();
      auto [p, ec] = std::from_chars(f.text.data(), end, v);
      if (f.text.empty() || ec != std::errc() || p != end || !std::isfinite(v)) {
        error({file, line_no, f.col}, "expected a finite number, got '" + printable(f.text) + "'");
        ok = false;
        if (errors >= kMaxErrors) break;
        continue;
      }
      row.values.push_back(v);
    }
    if (ok) rows.push_back(std::move(row));
  }
  if (rows.empty() && !diag.has_errors()) diag.error({file, 0, 0}, "no records (expected " + layouts_text(layouts) + ")");
  return rows;
}

}  // namespace vrg
