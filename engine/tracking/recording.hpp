// Recordings of a HID device (docs/tracking.md, recording format): a header line `# vrgraph-hid 1 vid=2833 pid=0021`,
// then one report per line, `HOST_TIME_US HEX_BYTES`, the bytes exactly as hidapi returned them, report id first.
// Lines starting with '#' after the header are comments; blank lines (or only spaces and tabs) are ignored.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vrg::tracking {

inline constexpr int kRecordingVersion = 1;
// The longest a recording may span, first report to last: a day. A replay steps through all of it.
inline constexpr int64_t kMaxRecordingSpan_us = int64_t(86400) * 1000000;
// What read_recording reads at most, about an hour of reports at 1 kHz, and so the longest `vrgraph track --record`
// writes.
inline constexpr size_t kMaxRecordingBytes = size_t(512) << 20;
inline constexpr double kMaxRecordSeconds = 3600;

struct RecordedReport {
  int64_t host_time_us = 0;  // when the read returned, on the recording host's steady clock
  std::vector<uint8_t> bytes;
  int line = 0;  // in the file it was read from
};

struct Recording {
  std::string path;  // the file it was read from, if any
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  std::vector<std::string> comments;  // written after the header, one "# " line each
  std::vector<RecordedReport> reports;

  // Seconds since the first report (the recording's own clock).
  double time_s(size_t report) const;
  double duration_s() const { return reports.empty() ? 0.0 : time_s(reports.size() - 1); }
};

// Throws vrg::InputError listing every problem (up to a limit) as name:line:col.
Recording parse_recording(std::string_view text, const std::string& name);
// parse_recording of a file; a file that cannot be read is an InputError naming it.
Recording read_recording(const std::string& path);

std::string format_recording(const Recording& recording);
// Atomically (engine/io/atomic_file.hpp): a failed write leaves no partial file. Throws vrg::RuntimeFailure.
void write_recording(const std::string& path, const Recording& recording);

}  // namespace vrg::tracking
