// A HID device that plays back recorded reports with their original timing (docs/tracking.md, devices): report k
// is due at the clock's start time plus its offset from the first report. On a ManualClock the playback takes no
// real time, which makes streaming tests exact; on the steady clock it paces a replay through the live path.
#pragma once

#include <map>
#include <mutex>
#include <vector>

#include "tracking/clock.hpp"
#include "tracking/hid_device.hpp"
#include "tracking/recording.hpp"

namespace vrg::tracking {

struct RecordedDeviceOptions {
  HidDeviceInfo info;  // path and ids to report; the recording's ids are used when these are 0
  // After this many reports the device behaves as unplugged (reads fail). Negative: never.
  long disconnect_after_reports = -1;
  // At the end of the recording: unplugged (true) or silent, every read timing out (false).
  bool disconnect_at_end = true;
  std::map<uint8_t, std::vector<uint8_t>> feature_reports;  // what get_feature_report returns, by id
  bool fail_sends = false;  // every send_feature_report fails
  std::string throw_on_read;  // non-empty: read throws std::runtime_error with this message (error injection)
};

struct SentReport {
  double time_s;  // on the device's clock
  std::vector<uint8_t> bytes;
};

class RecordedDevice : public HidDevice {
 public:
  // The first report is due at clock.now_s() when the device is made.
  RecordedDevice(Recording recording, Clock& clock, RecordedDeviceOptions options = {});

  HidRead read(std::span<uint8_t> buffer, int timeout_ms) override;
  std::optional<size_t> get_feature_report(uint8_t report_id, std::span<uint8_t> buffer) override;
  bool send_feature_report(std::span<const uint8_t> report) override;
  std::string last_error() const override;
  void close() override;
  const HidDeviceInfo& info() const override { return options_.info; }

  // Every feature report sent, in order, with the time it was sent. Safe while another thread reads.
  std::vector<SentReport> sent() const;
  size_t reports_delivered() const;

 private:
  bool unplugged() const;

  Recording recording_;
  Clock& clock_;
  RecordedDeviceOptions options_;
  double start_s_;
  mutable std::mutex mutex_;
  size_t next_ = 0;
  bool closed_ = false;
  std::vector<SentReport> sent_;
  std::string error_;
};

}  // namespace vrg::tracking
