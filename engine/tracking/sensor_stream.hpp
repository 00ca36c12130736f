// Streaming from a HID headset (docs/tracking.md, streaming): the feature reports read at open, the keep-alive sent
// before its interval runs out, a reader thread of its own feeding a bounded queue, and a clean end when the device
// goes away. The consumer drains raw reports and decodes them itself, the same way a replay does.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "tracking/clock.hpp"
#include "tracking/hid_device.hpp"
#include "tracking/report_queue.hpp"
#include "tracking/rift_features.hpp"

namespace vrg::tracking {

struct StreamOptions {
  size_t queue_reports = 4096;  // about 8 s of DK2/CV1 reports
  int read_timeout_ms = 100;    // the longest the reader waits before it looks at the clock and its stop flag
  int keep_alive_interval_ms = kKeepAliveInterval_ms;
  double keep_alive_margin_s = 0.2;  // re-sent when less than this is left of the interval
  bool set_head_frame = true;        // see read_device_features
};

struct StreamStats {
  uint64_t reports_read = 0;
  QueueDrops dropped;
  uint64_t keep_alives_sent = 0;
  uint64_t keep_alive_failures = 0;
};

class SensorStream {
 public:
  // protocol: from the product id; when unknown, the first sensor report decides, and keep-alives start then.
  // clock must outlive the stream.
  SensorStream(std::unique_ptr<HidDevice> device, std::optional<SensorProtocol> protocol, Clock& clock,
               StreamOptions options = {});
  // Stops the reader and closes the device.
  ~SensorStream();
  SensorStream(const SensorStream&) = delete;
  SensorStream& operator=(const SensorStream&) = delete;

  // Appends every report read since the last call, oldest first. Never waits for the reader.
  size_t drain(std::vector<RawReport>& out) { return queue_.drain(out); }
  // The reader has stopped for good (the device went away); end_message() says why.
  bool ended() const { return ended_.load(); }
  std::string end_message() const;
  StreamStats stats() const;
  const DeviceFeatures& features() const { return features_; }
  const HidDeviceInfo& device_info() const { return device_->info(); }

 private:
  void run();
  void keep_alive_if_due(double now_s);
  void end(std::string message);

  std::unique_ptr<HidDevice> device_;
  Clock& clock_;
  StreamOptions options_;
  DeviceFeatures features_;
  ReportQueue queue_;
  std::optional<SensorProtocol> protocol_;  // the reader's after construction
  double next_keep_alive_s_ = 0;            // the reader's after construction
  std::atomic<bool> stop_{false}, ended_{false};
  std::atomic<uint64_t> reports_read_{0}, keep_alives_sent_{0}, keep_alive_failures_{0};
  mutable std::mutex end_mutex_;
  std::string end_message_;
  std::thread reader_;
};

}  // namespace vrg::tracking
