// vrgraph track: lists headsets, tracks one live or from a recording, records, writes poses (docs/tracking.md).
#include "cmd_track.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/diagnostics.hpp"
#include "core/json_text.hpp"
#include "core/text.hpp"
#include "io/atomic_file.hpp"
#include "tool_main.hpp"
#include "tracking/enumeration.hpp"
#include "tracking/hidapi_device.hpp"
#include "tracking/orientation.hpp"
#include "tracking/prediction.hpp"
#include "tracking/recording.hpp"

namespace vrg::tool {
namespace {

using namespace vrg::tracking;

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kLiveSeconds = 10.0;
constexpr double kLineInterval_s = 0.1;

std::string hex4(uint16_t v) { return ids_string(0, v).substr(5); }

nlohmann::json device_json(const HidDeviceInfo& d) {
  return {{"path", d.path}, {"vendor_id", hex4(d.vendor_id)}, {"product_id", hex4(d.product_id)},
          {"interface", d.interface_number}, {"product", d.product}};
}

int list_headsets(bool json) {
  HidBackend& backend = hidapi_backend();
  const std::vector<ProbedDevice> found = probe_headsets(backend);
  const std::vector<HidDeviceInfo> seen = backend.enumerate(0, 0);
  const std::vector<std::string> nodes = hidraw_nodes();
  if (json) {
    nlohmann::json j = {{"headsets", nlohmann::json::array()}, {"hid_devices", nlohmann::json::array()},
                        {"hidraw_nodes", nodes}};
    for (const ProbedDevice& p : found) {
      nlohmann::json h = device_json(p.info);
      h["model"] = model_name(*p.model);
      h["opens"] = p.opens;
      if (!p.opens) h["open_error"] = p.open_error;
      if (p.display) h["display"] = display_info_text(*p.display);
      j["headsets"].push_back(h);
    }
    for (const HidDeviceInfo& d : seen) j["hid_devices"].push_back(device_json(d));
    std::printf("%s\n", json_text(j).c_str());
    return 0;
  }
  if (found.empty()) {
    std::printf("%s\n", no_headset_message(seen, nodes).c_str());
    return 0;
  }
  bool locked = false;
  for (const ProbedDevice& p : found) {
    std::printf("%s %s: ", model_name(*p.model), device_text(p.info).c_str());
    if (p.opens) {
      std::printf("opens%s\n", p.display ? ("; " + display_info_text(*p.display)).c_str() : "");
    } else {
      std::printf("cannot open: %s\n", p.open_error.c_str());
      locked = true;
    }
  }
  if (locked) std::printf("%s\n", access_advice().c_str());
  return 0;
}

std::string rejected_text(const PoseStats& s) {
  std::string out = std::to_string(s.rejected());
  std::vector<std::string> parts;
  for (int i = 0; i < kRejectReasonCount; ++i)
    if (s.rejected_by_reason[size_t(i)])
      parts.push_back(std::string(reject_reason_name(RejectReason(i))) + " " + std::to_string(s.rejected_by_reason[size_t(i)]));
  return parts.empty() ? out : out + " (" + join(parts, ", ") + ")";
}

std::string bias_text(const glm::dvec3& b) {
  return fixed(b.x * kDeg, 3) + " " + fixed(b.y * kDeg, 3) + " " + fixed(b.z * kDeg, 3) + " deg/s";
}

void print_line(double t_s, const std::optional<TrackedPose>& p, const PoseStats& s) {
  if (!p) {
    std::printf("t %6.2f s  waiting for the first sample\n", t_s);
    return;
  }
  const YawPitchRoll a = yaw_pitch_roll(p->orientation);
  std::printf("t %6.2f s  %4.0f Hz  yaw %7.2f  pitch %6.2f  roll %7.2f deg  bias %s  dropped %llu  rejected %llu\n",
              t_s, s.rate_hz, a.yaw_rad * kDeg, a.pitch_rad * kDeg, a.roll_rad * kDeg, bias_text(s.gyro_bias_rad_s).c_str(),
              (unsigned long long)s.dropped_samples, (unsigned long long)s.rejected());
}

struct Outcome {
  std::optional<TrackedPose> last;
  PoseStats stats;
  double duration_s = 0;
};

nlohmann::json summary_json(const PoseSource& source, const Outcome& o, const TrackArgs& a) {
  const SourceInfo& info = source.info();
  const PoseStats& s = o.stats;
  nlohmann::json by_reason = nlohmann::json::object();
  for (int i = 0; i < kRejectReasonCount; ++i) by_reason[reject_reason_name(RejectReason(i))] = s.rejected_by_reason[size_t(i)];
  nlohmann::json j = {
      {"source", info.description}, {"live", info.live}, {"vendor_id", hex4(info.vendor_id)},
      {"product_id", hex4(info.product_id)}, {"model", info.model ? model_name(*info.model) : ""},
      {"reports", s.reports}, {"samples", s.samples}, {"duration_s", o.duration_s}, {"rate_hz", s.rate_hz},
      {"rejected", {{"total", s.rejected()}, {"by_reason", by_reason}}}, {"dropped_reports", s.dropped_reports},
      {"dropped_samples", s.dropped_samples}, {"device_lost_samples", s.device_lost_samples},
      {"timestamp_resyncs", s.timestamp_resyncs}, {"keep_alives_sent", s.keep_alives_sent},
      {"keep_alive_failures", s.keep_alive_failures},
      {"gyro_bias_deg_s", {s.gyro_bias_rad_s.x * kDeg, s.gyro_bias_rad_s.y * kDeg, s.gyro_bias_rad_s.z * kDeg}},
      {"ended", s.ended}, {"end_message", s.end_message}, {"predict_ms", a.predict_ms}};
  if (o.last) {
    const YawPitchRoll y = yaw_pitch_roll(o.last->orientation);
    const glm::dquat& q = o.last->orientation;
    j["final"] = {{"sample_time_s", o.last->sample_time_s}, {"predicted_for_s", o.last->predicted_for_s},
                  {"orientation_wxyz", {q.w, q.x, q.y, q.z}}, {"yaw_deg", y.yaw_rad * kDeg},
                  {"pitch_deg", y.pitch_rad * kDeg}, {"roll_deg", y.roll_rad * kDeg}};
  }
  if (!a.poses.empty()) j["poses"] = a.poses;
  if (!a.record.empty()) j["record"] = a.record;
  return j;
}

void print_summary(const PoseSource& source, const Outcome& o, const TrackArgs& a) {
  const SourceInfo& info = source.info();
  const PoseStats& s = o.stats;
  std::printf("source:   %s", info.description.c_str());
  if (!info.live && info.model) std::printf(" (%s %s)", model_name(*info.model), ids_string(info.vendor_id, info.product_id).c_str());
  std::printf("\nsamples:  %llu in %s s (%s Hz), from %llu reports\n", (unsigned long long)s.samples,
              fixed(o.duration_s, 2).c_str(), fixed(s.rate_hz, 0).c_str(), (unsigned long long)s.reports);
  std::printf("rejected: %s\n", rejected_text(s).c_str());
  std::printf("dropped:  %llu reports (%llu samples) by a slow reader; %llu samples lost by the device\n",
              (unsigned long long)s.dropped_reports, (unsigned long long)s.dropped_samples,
              (unsigned long long)s.device_lost_samples);
  if (info.live)
    std::printf("keep-alives: %llu sent, %llu failed\n", (unsigned long long)s.keep_alives_sent,
                (unsigned long long)s.keep_alive_failures);
  if (o.last) {
    const YawPitchRoll y = yaw_pitch_roll(o.last->orientation);
    std::printf("final:    yaw %s, pitch %s, roll %s deg, predicted %s ms ahead of its sample\n",
                fixed(y.yaw_rad * kDeg, 2).c_str(), fixed(y.pitch_rad * kDeg, 2).c_str(), fixed(y.roll_rad * kDeg, 2).c_str(),
                fixed((o.last->predicted_for_s - o.last->sample_time_s) * 1e3, 1).c_str());
  }
  std::printf("gyroscope bias estimate: %s\n", bias_text(s.gyro_bias_rad_s).c_str());
  if (!a.poses.empty()) std::printf("poses:    %s\n", a.poses.c_str());
  if (!a.record.empty()) std::printf("recorded: %s\n", a.record.c_str());
}

// A replay on its own clock, as fast as it reads: lines every 100 ms of the recording (a day at most,
// tracking::kMaxRecordingSpan_us), or with none the whole of it at once.
Outcome run_replay(PoseSource& source, double seconds, bool lines) {
  Outcome o;
  o.duration_s = seconds > 0 ? std::min(seconds, source.info().duration_s) : source.info().duration_s;
  for (int64_t tick = 1;; ++tick) {
    const double t = lines ? std::min(double(tick) * kLineInterval_s, o.duration_s) : o.duration_s;
    o.last = source.pose_at(t);
    if (lines) print_line(t, o.last, source.stats());
    if (t >= o.duration_s) break;
  }
  o.stats = source.stats();
  return o;
}

// A live device: lines every 100 ms of the host clock until the time is up or the device goes away.
Outcome run_live(PoseSource& source, double seconds, bool lines) {
  Outcome o;
  const double start_s = steady_now_s(), end_s = start_s + seconds;
  for (int tick = 1;; ++tick) {
    const double due_s = std::min(start_s + tick * kLineInterval_s, end_s);
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(due_s))));
    o.last = source.pose_at(steady_now_s());
    const PoseStats s = source.stats();
    if (lines) print_line(due_s - start_s, o.last, s);
    if (due_s >= end_s || s.ended) break;
  }
  o.duration_s = steady_now_s() - start_s;
  o.stats = source.stats();
  return o;
}

}  // namespace

void add_track_options(CLI::App* cmd, TrackArgs& a) {
  CLI::Option* list = cmd->add_flag("--list", a.list, "list every headset found, with its path, ids and whether it opens");
  CLI::Option* tracker = cmd->add_option("--tracker", a.tracker, "the device: auto, VID:PID (hex) or a hidraw path")
                             ->capture_default_str();
  CLI::Option* record = cmd->add_option("--record", a.record, "write the reports read to this recording (docs/tracking.md)");
  CLI::Option* replay = cmd->add_option("--replay", a.replay, "read the reports from a recording instead of a device");
  CLI::Option* seconds = cmd->add_option("--seconds", a.seconds, "how long: a live device 10 s by default, a replay to its end")
                             ->check(finite_range(1e-3, 86400.0));
  CLI::Option* poses = cmd->add_option("--poses", a.poses, "write t_s,qw,qx,qy,qz for every sample (CSV)");
  CLI::Option* predict = cmd->add_option("--predict", a.predict_ms, "predict the poses this far ahead (up to the 50 ms horizon)")
                             ->check(finite_range(0.0, kDefaultPredictionHorizon_s * 1e3))->capture_default_str();
  cmd->add_flag("--json", a.json, "the list or the summary as JSON (no live lines)");
  for (CLI::Option* o : {tracker, record, replay, seconds, poses, predict}) list->excludes(o);
  replay->excludes(tracker);
}

int cmd_track(const TrackArgs& a) {
  if (a.list) return list_headsets(a.json);
  std::string csv;
  Recording recording;
  PoseSourceOptions options;
  std::optional<double> first_sample_s;
  if (!a.poses.empty()) {
    csv = "t_s,qw,qx,qy,qz\n";
    options.on_sample = [&](const TrackedPose& p) {
      const TrackedPose q = predict_pose(p, p.sample_time_s + a.predict_ms * 1e-3, options.prediction_horizon_s);
      if (!first_sample_s) first_sample_s = p.sample_time_s;
      char line[160];
      std::snprintf(line, sizeof line, "%.6f,%.9f,%.9f,%.9f,%.9f\n", q.predicted_for_s - *first_sample_s,
                    q.orientation.w, q.orientation.x, q.orientation.y, q.orientation.z);
      csv += line;
    };
  }
  if (!a.record.empty()) {
    options.on_report = [&](double host_time_s, std::span<const uint8_t> bytes) {
      recording.reports.push_back({std::llround(host_time_s * 1e6), std::vector<uint8_t>(bytes.begin(), bytes.end()), 0});
    };
  }
  // A live recording holds what a replay can read back (tracking::kMaxRecordingBytes).
  if (a.replay.empty() && !a.record.empty() && a.seconds > kMaxRecordSeconds)
    throw InputError("--seconds " + fixed(a.seconds, 1) + " with --record: a recording holds up to " +
                     fixed(kMaxRecordSeconds, 0) + " s of reports, what a replay reads back");
  std::unique_ptr<PoseSource> source = open_pose_source(a.replay.empty() ? a.tracker : "replay:" + a.replay, options);
  const bool live = source->info().live;
  if (!a.json && live) std::printf("tracking %s\n", source->info().description.c_str());
  const Outcome o = live ? run_live(*source, a.seconds > 0 ? a.seconds : kLiveSeconds, !a.json)
                         : run_replay(*source, a.seconds, !a.json);
  // A device that sent nothing gives nothing to write (and a recording of no reports could not be replayed).
  if (live && o.stats.reports == 0 && (!a.poses.empty() || !a.record.empty()))
    throw RuntimeFailure("no reports from " + source->info().description + " in " + fixed(o.duration_s, 1) +
                         " s: nothing written" + (o.stats.ended ? " (" + o.stats.end_message + ")" : ""));
  if (!a.poses.empty()) io::write_bytes_atomically(a.poses, csv);
  if (!a.record.empty()) {
    recording.vendor_id = source->info().vendor_id;
    recording.product_id = source->info().product_id;
    recording.comments.push_back("recorded by vrgraph track from " + source->info().description);
    write_recording(a.record, recording);
  }
  if (a.json) {
    std::printf("%s\n", json_text(summary_json(*source, o, a)).c_str());
  } else {
    print_summary(*source, o, a);
  }
  // A device that went away before the time was up is a runtime failure, after what it gave was written.
  if (live && o.stats.ended) throw RuntimeFailure(o.stats.end_message);
  return 0;
}

}  // namespace vrg::tool
