#include "frame_stats.hpp"

#include <algorithm>
#include <cmath>

namespace vrg::hmdview {
namespace {

constexpr size_t kCsvFlushBytes = size_t(64) << 10;  // rows are appended to the file in blocks of about this much

void print_summary_row(std::FILE* out, const char* what, const Summary& s) {
  if (s.count == 0) {
    std::fprintf(out, "%-28s n/a\n", what);
    return;
  }
  std::fprintf(out, "%-28s %9.3f %9.3f %9.3f %9.3f\n", what, s.median, s.p95, s.p99, s.max);
}

std::string num(double v) { return std::isnan(v) ? std::string() : std::to_string(v); }

}  // namespace

FrameStats::FrameStats(std::vector<std::string> pass_names, double refresh_hz, const std::string& csv)
    : pass_names_(std::move(pass_names)), refresh_hz_(refresh_hz), pass_(pass_names_.size()) {
  if (csv.empty()) return;
  csv_.emplace(csv);
  csv_passes_ = pass_names_;
  for (size_t p = 0; p < pass_names_.size(); ++p) csv_column_.push_back(int(p));
  csv_pending_ = "frame,t_s,sample_s,cpu_ms,interval_ms,latency_ms,late_latency_ms";
  for (const std::string& p : csv_passes_) csv_pending_ += "," + p + "_ms";
  csv_pending_ += "\n";
}

void FrameStats::presented(const FrameRecord& r) {
  // A frame that took more than one and a half refresh periods missed at least one vertical blank.
  if (frames_ > 0 && r.interval_ms > 1500.0 / refresh_hz_) ++missed_;
  if (frames_ == 0) {
    first_frame_ = r.frame;
    first_t_ = r.t_s;
  }
  ++frames_;
  last_t_ = r.t_s;
  ++second_frames_;
  // The first frame's interval runs from the start, before anything was shown; every later one is a frame's.
  if (r.frame != first_frame_) second_interval_.push_back(r.interval_ms);
  if (!std::isnan(r.latency_ms)) second_latency_.push_back(r.latency_ms);
  if (const auto it = early_.find(r.frame); it != early_.end()) {  // completed already: finished now, never kept
    FrameRecord done = r;
    done.pass_ms = it->second.pass_ms;
    done.cpu_ms = it->second.cpu_ms;
    early_.erase(it);
    finish(done);
    return;
  }
  open_[r.frame] = r;
}

void FrameStats::completed(const graph::CompletedFrame& f) {
  ++completed_;
  recorded_ += f.timing.recorded;
  if (!std::isnan(f.timing.cpu_ms)) second_cpu_.push_back(f.timing.cpu_ms);
  const auto it = open_.find(f.timing.frame);
  if (it == open_.end()) {
    early_[f.timing.frame] = f.timing;
    return;
  }
  it->second.pass_ms = f.timing.pass_ms;
  it->second.cpu_ms = f.timing.cpu_ms;
  finish(it->second);
  open_.erase(it);
}

void FrameStats::finish(FrameRecord& r) {
  if (r.frame != first_frame_) interval_.add(r.interval_ms);
  cpu_.add(r.cpu_ms);
  latency_.add(r.latency_ms);
  late_latency_.add(r.late_latency_ms);
  for (size_t p = 0; p < pass_.size() && p < r.pass_ms.size(); ++p) pass_[p].add(r.pass_ms[p]);
  if (!csv_) return;
  csv_pending_ += std::to_string(r.frame) + "," + num(r.t_s) + "," + num(r.sample_s) + "," + num(r.cpu_ms) + "," +
                  num(r.interval_ms) + "," + num(r.latency_ms) + "," + num(r.late_latency_ms);
  std::vector<double> column(csv_passes_.size(), NAN);
  for (size_t p = 0; p < csv_column_.size() && p < r.pass_ms.size(); ++p)
    if (csv_column_[p] >= 0) column[size_t(csv_column_[p])] = r.pass_ms[p];
  for (double v : column) csv_pending_ += "," + num(v);
  csv_pending_ += "\n";
  if (csv_pending_.size() >= kCsvFlushBytes) {
    csv_->append(csv_pending_);
    csv_pending_.clear();
  }
}

void FrameStats::set_pass_names(std::vector<std::string> names) {
  if (names == pass_names_) return;
  pass_names_ = std::move(names);
  pass_.assign(pass_names_.size(), StreamSummary{});
  csv_column_.clear();
  for (const std::string& n : pass_names_) {
    const auto it = std::find(csv_passes_.begin(), csv_passes_.end(), n);
    csv_column_.push_back(it == csv_passes_.end() ? -1 : int(it - csv_passes_.begin()));
  }
}

void FrameStats::print_second(std::FILE* out) {
  if (frames_ == 0 || last_t_ - second_t_ < 1.0) return;
  const Summary interval = summarize(second_interval_), cpu = summarize(second_cpu_), latency = summarize(second_latency_);
  char latency_text[32] = "n/a";
  if (latency.count) std::snprintf(latency_text, sizeof latency_text, "%.2f ms", latency.median);
  std::fprintf(out, "t %6.1f s  %6.1f fps  frame %7.2f ms  cpu %6.2f ms  sample to present %s  missed %d\n", last_t_,
               double(second_frames_) / (last_t_ - second_t_), interval.median, cpu.median, latency_text, missed_);
  second_frames_ = 0;
  second_t_ = last_t_;
  second_interval_.clear();
  second_cpu_.clear();
  second_latency_.clear();
}

void FrameStats::print_summary(std::FILE* out) const {
  // N frames presented span N - 1 intervals, from the first present to the last.
  const double span = frames_ > 1 ? last_t_ - first_t_ : 0;
  std::fprintf(out, "frames: %lld in %.2f s (%.1f fps), %d missed against %.0f Hz\n", frames_, last_t_,
               span > 0 ? double(frames_ - 1) / span : 0.0, missed_, refresh_hz_);
  std::fprintf(out, "commands recorded for %lld of %lld frames (again when a pass's commands or the image change)\n",
               recorded_, completed_);
  std::fprintf(out, "%-28s %9s %9s %9s %9s\n", "ms", "median", "p95", "p99", "max");
  print_summary_row(out, "frame interval", interval_.summary());
  print_summary_row(out, "cpu", cpu_.summary());
  print_summary_row(out, "sample to present", latency_.summary());
  print_summary_row(out, "late sample to present", late_latency_.summary());
  for (size_t p = 0; p < pass_names_.size(); ++p)
    print_summary_row(out, ("  pass " + pass_names_[p]).c_str(), pass_[p].summary());
}

void FrameStats::finish_csv() {
  if (!csv_) return;
  csv_->append(csv_pending_);
  csv_pending_.clear();
  csv_->sync();
  csv_->rename_over_target();
  io::sync_folder(csv_->folder());
  csv_.reset();
}

}  // namespace vrg::hmdview
