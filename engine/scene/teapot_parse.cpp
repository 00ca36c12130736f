// Reader of the teapot data format (see teapot.hpp). Each record is one line, so errors name the line.
#include <charconv>
#include <cmath>
#include <string>

#include "core/diagnostics.hpp"
#include "scene/teapot.hpp"
#include "scene/teapot_data.hpp"

namespace vrg::scene {
namespace {

struct Record {
  int line;
  std::vector<std::string_view> fields;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Non-blank lines that are not comments, split at commas.
std::vector<Record> records(std::string_view text) {
  std::vector<Record> out;
  int line = 0;
  while (!text.empty()) {
    const size_t nl = text.find('\n');
    const std::string_view raw = trim(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    ++line;
    if (raw.empty() || raw.front() == '#') continue;
    Record r{line, {}};
    for (std::string_view rest = raw;;) {
      const size_t comma = rest.find(',');
      r.fields.push_back(trim(rest.substr(0, comma)));
      if (comma == std::string_view::npos) break;
      rest = rest.substr(comma + 1);
    }
    out.push_back(std::move(r));
  }
  return out;
}

[[noreturn]] void fail(const std::string& name, int line, const std::string& message) {
  Diagnostics d;
  d.error({name, line, 0}, "teapot data: " + message);
  throw InputError(d);
}

template <typename T>
T number(const std::string& name, int line, std::string_view field) {
  T value{};
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size())
    fail(name, line, "expected a number, got '" + std::string(field) + "'");
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(value)) fail(name, line, "expected a finite number, got '" + std::string(field) + "'");
  return value;
}

// A count line: one positive integer.
size_t count_at(const std::vector<Record>& recs, size_t at, const std::string& name, const char* what) {
  if (at >= recs.size()) fail(name, recs.empty() ? 0 : recs.back().line, std::string("missing the ") + what);
  const Record& r = recs[at];
  if (r.fields.size() != 1) fail(name, r.line, std::string("expected the ") + what + " alone on its line");
  const long long n = number<long long>(name, r.line, r.fields[0]);
  if (n <= 0) fail(name, r.line, std::string("the ") + what + " must be positive");
  return size_t(n);
}

}  // namespace

std::vector<std::array<glm::dvec3, 16>> parse_teapot_patches(std::string_view text, const std::string& name) {
  const std::vector<Record> recs = records(text);
  const size_t patch_count = count_at(recs, 0, name, "patch count");
  const size_t point_at = 1 + patch_count;
  const size_t point_count = count_at(recs, point_at, name, "control point count");
  if (recs.size() != point_at + 1 + point_count)
    fail(name, recs.back().line,
         "expected " + std::to_string(point_count) + " control points after the count, found " +
             std::to_string(recs.size() - point_at - 1));
  std::vector<glm::dvec3> points;
  for (size_t k = 0; k < point_count; ++k) {
    const Record& r = recs[point_at + 1 + k];
    if (r.fields.size() != 3) fail(name, r.line, "expected 'x,y,z', got " + std::to_string(r.fields.size()) +
                                                     " fields");
    points.emplace_back(number<double>(name, r.line, r.fields[0]), number<double>(name, r.line, r.fields[1]),
                        number<double>(name, r.line, r.fields[2]));
  }
  std::vector<std::array<glm::dvec3, 16>> patches(patch_count);
  for (size_t p = 0; p < patch_count; ++p) {
    const Record& r = recs[1 + p];
    if (r.fields.size() != 16)
      fail(name, r.line, "expected 16 control point indices, got " + std::to_string(r.fields.size()));
    for (size_t k = 0; k < 16; ++k) {
      const long long index = number<long long>(name, r.line, r.fields[k]);
      if (index < 1 || size_t(index) > point_count)
        fail(name, r.line, "control point index " + std::to_string(index) + " is outside 1.." +
                               std::to_string(point_count));
      patches[p][k] = points[size_t(index - 1)];  // the data is one-based
    }
  }
  return patches;
}

const std::vector<std::array<glm::dvec3, 16>>& teapot_patches() {
  static const std::vector<std::array<glm::dvec3, 16>> parsed =
      parse_teapot_patches(teapot_data_text(), "engine/scene/data/utah_teapot.txt");
  return parsed;
}

}  // namespace vrg::scene
