#include "frame_stats.hpp"

#include <algorithm>
#include <cmath>

#include "io/atomic_file.hpp"

namespace vrg::hmdview {
namespace {

std::vector<double> column(const std::vector<FrameRecord>& rs, size_t from, double FrameRecord::*field) {
  std::vector<double> v;
  for (size_t i = from; i < rs.size(); ++i)
    if (!std::isnan(rs[i].*field)) v.push_back(rs[i].*field);
  return v;
}

void print_summary_row(std::FILE* out, const char* what, const Summary& s) {
  if (s.count == 0) {
    std::fprintf(out, "%-28s n/a\n", what);
    return;
  }
  std::fprintf(out, "%-28s %9.3f %9.3f %9.3f %9.3f\n", what, s.median, s.p95, s.p99, s.max);
}

}  // namespace

FrameStats::FrameStats(std::vector<std::string> pass_names, double refresh_hz)
    : pass_names_(std::move(pass_names)), refresh_hz_(refresh_hz) {}

void FrameStats::presented(const FrameRecord& r) {
  // A frame that took more than one and a half refresh periods missed at least one vertical blank.
  if (!records_.empty() && r.interval_ms > 1500.0 / refresh_hz_) ++missed_;
  index_[r.frame] = records_.size();
  records_.push_back(r);
  if (const auto it = early_.find(r.frame); it != early_.end()) {
    records_.back().pass_ms = it->second.pass_ms;
    records_.back().cpu_ms = it->second.cpu_ms;
    early_.erase(it);
  }
}

void FrameStats::completed(const graph::CompletedFrame& f) {
  ++completed_;
  recorded_ += f.timing.recorded;
  const auto it = index_.find(f.timing.frame);
  if (it == index_.end()) {
    early_[f.timing.frame] = f.timing;
    return;
  }
  records_[it->second].pass_ms = f.timing.pass_ms;
  records_[it->second].cpu_ms = f.timing.cpu_ms;
  index_.erase(it);
}

void FrameStats::set_pass_names(std::vector<std::string> names) {
  if (names == pass_names_) return;
  pass_names_ = std::move(names);
  for (FrameRecord& r : records_) r.pass_ms.clear();
}

void FrameStats::print_second(std::FILE* out) {
  if (records_.empty() || records_.back().t_s - second_t_ < 1.0) return;
  // The first frame's interval runs from the start, before anything was shown; every later one is a frame's.
  const Summary interval = summarize(column(records_, std::max<size_t>(second_start_, 1), &FrameRecord::interval_ms));
  const Summary cpu = summarize(column(records_, second_start_, &FrameRecord::cpu_ms));
  const Summary latency = summarize(column(records_, second_start_, &FrameRecord::latency_ms));
  const double n = double(records_.size() - second_start_), seconds = records_.back().t_s - second_t_;
  char latency_text[32] = "n/a";
  if (latency.count) std::snprintf(latency_text, sizeof latency_text, "%.2f ms", latency.median);
  std::fprintf(out, "t %6.1f s  %6.1f fps  frame %7.2f ms  cpu %6.2f ms  sample to present %s  missed %d\n",
               records_.back().t_s, n / seconds, interval.median, cpu.median, latency_text, missed_);
  second_start_ = records_.size();
  second_t_ = records_.back().t_s;
}

void FrameStats::print_summary(std::FILE* out) const {
  const double seconds = records_.empty() ? 0 : records_.back().t_s;
  // N frames presented span N - 1 intervals, from the first present to the last.
  const double span = records_.size() > 1 ? records_.back().t_s - records_.front().t_s : 0;
  std::fprintf(out, "frames: %zu in %.2f s (%.1f fps), %d missed against %.0f Hz\n", records_.size(), seconds,
               span > 0 ? double(records_.size() - 1) / span : 0.0, missed_, refresh_hz_);
  std::fprintf(out, "commands recorded for %lld of %lld frames (again when a pass's commands or the image change)\n",
               recorded_, completed_);
  std::fprintf(out, "%-28s %9s %9s %9s %9s\n", "ms", "median", "p95", "p99", "max");
  print_summary_row(out, "frame interval", summarize(column(records_, 1, &FrameRecord::interval_ms)));
  print_summary_row(out, "cpu", summarize(column(records_, 0, &FrameRecord::cpu_ms)));
  print_summary_row(out, "sample to present", summarize(column(records_, 0, &FrameRecord::latency_ms)));
  print_summary_row(out, "late sample to present", summarize(column(records_, 0, &FrameRecord::late_latency_ms)));
  for (size_t p = 0; p < pass_names_.size(); ++p) {
    std::vector<double> v;
    for (const FrameRecord& r : records_)
      if (p < r.pass_ms.size()) v.push_back(r.pass_ms[p]);
    print_summary_row(out, ("  pass " + pass_names_[p]).c_str(), summarize(v));
  }
}

void FrameStats::write_csv(const std::string& path) const {
  std::string csv = "frame,t_s,sample_s,cpu_ms,interval_ms,latency_ms,late_latency_ms";
  for (const std::string& p : pass_names_) csv += "," + p + "_ms";
  csv += "\n";
  auto num = [](double v) { return std::isnan(v) ? std::string() : std::to_string(v); };
  for (const FrameRecord& r : records_) {
    csv += std::to_string(r.frame) + "," + num(r.t_s) + "," + num(r.sample_s) + "," + num(r.cpu_ms) + "," +
           num(r.interval_ms) + "," +
           num(r.latency_ms) + "," + num(r.late_latency_ms);
    for (size_t p = 0; p < pass_names_.size(); ++p) csv += "," + (p < r.pass_ms.size() ? num(r.pass_ms[p]) : "");
    csv += "\n";
  }
  io::write_bytes_atomically(path, csv);
}

}  // namespace vrg::hmdview
