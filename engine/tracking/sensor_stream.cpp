#include "tracking/sensor_stream.hpp"

#include <algorithm>
#include <cmath>

namespace vrg::tracking {

SensorStream::SensorStream(std::unique_ptr<HidDevice> device, std::optional<SensorProtocol> protocol, Clock& clock,
                           StreamOptions options)
    : device_(std::move(device)),
      clock_(clock),
      options_(options),
      queue_(options.queue_reports),
      protocol_(protocol) {
  features_ = read_device_features(*device_, options_.set_head_frame);
  next_keep_alive_s_ = clock_.now_s();
  if (protocol_) keep_alive_if_due(next_keep_alive_s_);
  reader_ = std::thread([this] { run(); });
}

SensorStream::~SensorStream() {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
  device_->close();
}

std::string SensorStream::end_message() const {
  std::lock_guard lock(end_mutex_);
  return end_message_;
}

StreamStats SensorStream::stats() const {
  return {reports_read_.load(), queue_.drops(), keep_alives_sent_.load(), keep_alive_failures_.load()};
}

void SensorStream::end(std::string message) {
  {
    std::lock_guard lock(end_mutex_);
    end_message_ = std::move(message);
  }
  ended_ = true;
}

void SensorStream::keep_alive_if_due(double now_s) {
  if (!protocol_ || now_s < next_keep_alive_s_) return;
  if (device_->send_feature_report(keep_alive_report(*protocol_, options_.keep_alive_interval_ms))) {
    ++keep_alives_sent_;
    next_keep_alive_s_ = now_s + options_.keep_alive_interval_ms * 1e-3 - options_.keep_alive_margin_s;
  } else {
    // Tried again soon: the device streams on until the previous interval runs out.
    ++keep_alive_failures_;
    next_keep_alive_s_ = now_s + 0.1;
  }
}

void SensorStream::run() {
  RawReport report;
  try {
    while (!stop_) {
      const double now_s = clock_.now_s();
      keep_alive_if_due(now_s);
      // Wake for the next keep-alive even when the device says nothing.
      int timeout_ms = options_.read_timeout_ms;
      if (protocol_)
        timeout_ms = std::clamp(int(std::ceil((next_keep_alive_s_ - now_s) * 1e3)), 1, options_.read_timeout_ms);
      const HidRead r = device_->read(report.bytes, timeout_ms);
      if (r.status == HidReadStatus::disconnected) {
        end("the device at " + device_->info().path + " stopped responding (" + device_->last_error() +
            "); it was probably unplugged: plug it in and open it again");
        return;
      }
      if (r.status == HidReadStatus::timeout || r.size == 0) continue;
      report.host_time_s = clock_.now_s();
      report.size = uint16_t(std::min(r.size, report.bytes.size()));
      if (!protocol_) {
        protocol_ = protocol_of_report_id(report.bytes[0]);
        next_keep_alive_s_ = report.host_time_s;
      }
      ++reports_read_;
      queue_.push(report);
    }
  } catch (const std::exception& e) {
    end("the reader of " + device_->info().path + " failed: " + e.what());
  }
}

}  // namespace vrg::tracking
