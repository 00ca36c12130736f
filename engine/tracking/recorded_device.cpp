#include "tracking/recorded_device.hpp"

#include <algorithm>
#include <stdexcept>

namespace vrg::tracking {

RecordedDevice::RecordedDevice(Recording recording, Clock& clock, RecordedDeviceOptions options)
    : recording_(std::move(recording)), clock_(clock), options_(std::move(options)), start_s_(clock.now_s()) {
  if (options_.info.vendor_id == 0 && options_.info.product_id == 0) {
    options_.info.vendor_id = recording_.vendor_id;
    options_.info.product_id = recording_.product_id;
  }
  if (options_.info.path.empty()) options_.info.path = "recording:" + recording_.path;
}

bool RecordedDevice::unplugged() const {
  if (closed_) return true;
  if (options_.disconnect_after_reports >= 0 && next_ >= size_t(options_.disconnect_after_reports)) return true;
  return next_ >= recording_.reports.size() && options_.disconnect_at_end;
}

HidRead RecordedDevice::read(std::span<uint8_t> buffer, int timeout_ms) {
  if (!options_.throw_on_read.empty()) throw std::runtime_error(options_.throw_on_read);
  std::unique_lock lock(mutex_);
  if (unplugged()) {
    error_ = closed_ ? "device closed" : "No such device";
    return {HidReadStatus::disconnected, 0};
  }
  const double now_s = clock_.now_s();
  const double deadline_s = now_s + std::max(0, timeout_ms) * 1e-3;
  if (next_ >= recording_.reports.size()) {
    lock.unlock();
    clock_.sleep_until_s(deadline_s);
    return {HidReadStatus::timeout, 0};
  }
  const double due_s = start_s_ + recording_.time_s(next_);
  if (due_s > deadline_s) {
    lock.unlock();
    clock_.sleep_until_s(deadline_s);
    return {HidReadStatus::timeout, 0};
  }
  const std::vector<uint8_t>& bytes = recording_.reports[next_++].bytes;
  lock.unlock();
  clock_.sleep_until_s(due_s);
  const size_t n = std::min(bytes.size(), buffer.size());
  std::copy_n(bytes.begin(), n, buffer.begin());
  return {HidReadStatus::report, n};
}

std::optional<size_t> RecordedDevice::get_feature_report(uint8_t report_id, std::span<uint8_t> buffer) {
  std::lock_guard lock(mutex_);
  const auto it = options_.feature_reports.find(report_id);
  if (it == options_.feature_reports.end() || closed_) {
    error_ = "no feature report " + std::to_string(report_id);
    return std::nullopt;
  }
  const size_t n = std::min(it->second.size(), buffer.size());
  std::copy_n(it->second.begin(), n, buffer.begin());
  return n;
}

bool RecordedDevice::send_feature_report(std::span<const uint8_t> report) {
  std::lock_guard lock(mutex_);
  if (options_.fail_sends || unplugged()) {
    error_ = "Broken pipe";
    return false;
  }
  sent_.push_back({clock_.now_s() - start_s_, std::vector<uint8_t>(report.begin(), report.end())});
  return true;
}

std::string RecordedDevice::last_error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void RecordedDevice::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
}

std::vector<SentReport> RecordedDevice::sent() const {
  std::lock_guard lock(mutex_);
  return sent_;
}

size_t RecordedDevice::reports_delivered() const {
  std::lock_guard lock(mutex_);
  return next_;
}

}  // namespace vrg::tracking
