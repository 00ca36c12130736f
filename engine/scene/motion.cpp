#include "scene/motion.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/csv.hpp"
#include "core/diagnostics.hpp"
#include "core/read_file.hpp"
#include "core/yaml_util.hpp"

namespace vrg::scene {
namespace {

constexpr double kUnitTolerance = 1e-3;  // a quaternion printed with 4 decimals is still a rotation

const char* kMotionHelp =
    "expected yaw:DEG_PER_S, pitch:DEG_PER_S, roll:DEG_PER_S, nod:AMPLITUDE_DEG[:PERIOD_S], "
    "shake:AMPLITUDE_DEG[:PERIOD_S] or still";

bool parse_double(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  return !s.empty() && ec == std::errc() && p == end && std::isfinite(v);
}

// Index of the last row at or before t (times strictly increasing), and the fraction towards the next.
template <class T, class F>
T sample(const std::vector<double>& times, const std::vector<T>& values, double t, F lerp) {
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  const size_t i = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  return lerp(values[i], values[i + 1], (t - times[i]) / (times[i + 1] - times[i]));
}

void check_increasing(const std::vector<CsvRow>& rows, const std::string& file, Diagnostics& diag) {
  for (size_t i = 1; i < rows.size(); ++i)
    if (!(rows[i].values[0] > rows[i - 1].values[0]))
      diag.error({file, rows[i].line, 1}, "time " + std::to_string(rows[i].values[0]) + " s does not follow " +
                                              std::to_string(rows[i - 1].values[0]) +
                                              " s (line " + std::to_string(rows[i - 1].line) +
                                              "): times must increase strictly");
}

// A path file is a recording of sorts, larger than a graph: an hour of poses at 60 Hz is some 15 MiB.
constexpr size_t kMaxPathFileBytes = size_t(64) << 20;

std::string text_of(const std::string& path) {
  Diagnostics diag;
  auto text = read_text_file(path, diag, kMaxPathFileBytes);
  if (!text) throw InputError(diag);
  return *text;
}

}  // namespace

Motion parse_motion(const std::string& spec) {
  const std::string where = "--motion " + spec + ": ";
  if (spec == "still") return {};
  const size_t colon = spec.find(':');
  if (colon == std::string::npos) throw InputError(where + kMotionHelp);
  const std::string name = spec.substr(0, colon), rest = spec.substr(colon + 1);
  Motion m;
  const std::pair<const char*, Motion::Kind> kinds[] = {{"yaw", Motion::Kind::yaw},   {"pitch", Motion::Kind::pitch},
                                                        {"roll", Motion::Kind::roll}, {"nod", Motion::Kind::nod},
                                                        {"shake", Motion::Kind::shake}};
  bool known = false;
  for (const auto& [n, k] : kinds)
    if (name == n) m.kind = k, known = true;
  if (!known) throw InputError(where + "unknown motion '" + name + "'; " + kMotionHelp);
  const bool periodic = m.kind == Motion::Kind::nod || m.kind == Motion::Kind::shake;
  const size_t colon2 = rest.find(':');
  const std::string value = rest.substr(0, colon2);
  if (!parse_double(value, m.value)) throw InputError(where + "'" + value + "' is not a finite number; " + kMotionHelp);
  if (colon2 != std::string::npos) {
    const std::string period = rest.substr(colon2 + 1);
    if (!periodic) throw InputError(where + "only nod and shake take a period; " + kMotionHelp);
    if (!parse_double(period, m.period_s) || !(m.period_s > 0))
      throw InputError(where + "the period must be a positive number of seconds, got '" + period + "'");
  }
  if (periodic && std::abs(m.value) > 90) throw InputError(where + "the amplitude must be at most 90 degrees");
  return m;
}

optics::HeadPose motion_pose(const Motion& m, double t) {
  const double wave = std::sin(2 * std::numbers::pi * t / m.period_s);
  optics::HeadPose p;
  switch (m.kind) {
    case Motion::Kind::still: break;
    case Motion::Kind::yaw: p.orientation = optics::from_yaw_pitch_roll_deg(m.value * t, 0, 0); break;
    case Motion::Kind::pitch: p.orientation = optics::from_yaw_pitch_roll_deg(0, m.value * t, 0); break;
    case Motion::Kind::roll: p.orientation = optics::from_yaw_pitch_roll_deg(0, 0, m.value * t); break;
    case Motion::Kind::nod: p.orientation = optics::from_yaw_pitch_roll_deg(0, m.value * wave, 0); break;
    case Motion::Kind::shake: p.orientation = optics::from_yaw_pitch_roll_deg(m.value * wave, 0, 0); break;
  }
  return p;
}

PosePath PosePath::read(const std::string& path) { return parse(text_of(path), path); }

PosePath PosePath::parse(const std::string& text, const std::string& file) {
  Diagnostics diag;
  const auto rows = parse_csv_numbers(text, file, {{"t_s", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz"}}, diag);
  check_increasing(rows, file, diag);
  PosePath p;
  for (const CsvRow& r : rows) {
    const auto& v = r.values;
    const glm::dquat q(v[4], v[5], v[6], v[7]);
    const double norm = glm::length(q);
    if (!(std::abs(norm - 1) <= kUnitTolerance)) {
      diag.error({file, r.line, 1}, "the quaternion (" + std::to_string(v[4]) + ", " + std::to_string(v[5]) + ", " +
                                        std::to_string(v[6]) + ", " + std::to_string(v[7]) + ") has length " +
                                        std::to_string(norm) + ", not 1");
      continue;
    }
    p.times_.push_back(v[0]);
    p.poses_.push_back({{v[1], v[2], v[3]}, q / norm});
  }
  if (diag.has_errors()) throw InputError(diag);
  return p;
}

optics::HeadPose PosePath::at(double t) const { return sample(times_, poses_, t, optics::interpolate); }

GazePath GazePath::read(const std::string& path) { return parse(text_of(path), path); }

GazePath GazePath::parse(const std::string& text, const std::string& file) {
  Diagnostics diag;
  const auto rows = parse_csv_numbers(text, file, {{"t_s", "u", "v"}, {"t_s", "u_left", "v_left", "u_right", "v_right"}},
                                      diag);
  check_increasing(rows, file, diag);
  GazePath g;
  for (const CsvRow& r : rows) {
    const auto& v = r.values;
    bool on_image = true;
    for (size_t i = 1; i < v.size(); ++i) on_image &= v[i] >= 0 && v[i] <= 1;
    if (!on_image) {
      diag.error({file, r.line, 1}, "the gaze must lie on the image: every u and v in [0, 1]");
      continue;
    }
    const glm::dvec2 left{v[1], v[2]};
    const glm::dvec2 right = v.size() == 5 ? glm::dvec2{v[3], v[4]} : left;
    g.times_.push_back(v[0]);
    g.gaze_.push_back({left, right});
  }
  if (diag.has_errors()) throw InputError(diag);
  return g;
}

std::array<glm::dvec2, 2> GazePath::at(double t) const {
  return sample(times_, gaze_, t, [](const std::array<glm::dvec2, 2>& a, const std::array<glm::dvec2, 2>& b, double f) {
    return std::array<glm::dvec2, 2>{a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f};
  });
}

}  // namespace vrg::scene
