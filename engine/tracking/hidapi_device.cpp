#include "tracking/hidapi_device.hpp"

#include <hidapi.h>

#include <cwchar>
#include <mutex>

#include "tracking/clock.hpp"

namespace vrg::tracking {
namespace {

// hidapi's strings are wide; the names and reasons it gives are ASCII in practice, anything else becomes '?'.
std::string narrow(const wchar_t* text) {
  std::string out;
  if (!text) return out;
  for (; *text; ++text) out += (*text > 0 && *text < 128) ? char(*text) : '?';
  return out;
}

std::string error_of(hid_device* device) {
  const std::string reason = narrow(hid_error(device));
  return reason.empty() ? std::string("unknown hidapi error") : reason;
}

class HidapiDevice : public HidDevice {
 public:
  HidapiDevice(hid_device* device, HidDeviceInfo info) : device_(device), info_(std::move(info)) {}
  ~HidapiDevice() override { close(); }

  HidRead read(std::span<uint8_t> buffer, int timeout_ms) override {
    const int n = hid_read_timeout(device_, buffer.data(), buffer.size(), timeout_ms);
    if (n < 0) {
      error_ = error_of(device_);
      return {HidReadStatus::disconnected, 0};
    }
    if (n == 0) return {HidReadStatus::timeout, 0};
    return {HidReadStatus::report, size_t(n)};
  }

  std::optional<size_t> get_feature_report(uint8_t report_id, std::span<uint8_t> buffer) override {
    if (buffer.empty()) return std::nullopt;
    buffer[0] = report_id;
    const int n = hid_get_feature_report(device_, buffer.data(), buffer.size());
    if (n < 0) {
      error_ = error_of(device_);
      return std::nullopt;
    }
    return size_t(n);
  }

  bool send_feature_report(std::span<const uint8_t> report) override {
    if (hid_send_feature_report(device_, report.data(), report.size()) < 0) {
      error_ = error_of(device_);
      return false;
    }
    return true;
  }

  std::string last_error() const override { return error_; }

  void close() override {
    if (device_) hid_close(device_);
    device_ = nullptr;
  }

  const HidDeviceInfo& info() const override { return info_; }

 private:
  hid_device* device_;
  HidDeviceInfo info_;
  std::string error_;
};

class HidapiBackend : public HidBackend {
 public:
  std::vector<HidDeviceInfo> enumerate(uint16_t vendor_id, uint16_t product_id) override {
    init();
    std::vector<HidDeviceInfo> out;
    hid_device_info* list = hid_enumerate(vendor_id, product_id);
    for (const hid_device_info* d = list; d; d = d->next) {
      out.push_back({d->path ? d->path : "", d->vendor_id, d->product_id, d->interface_number,
                     narrow(d->product_string), narrow(d->serial_number)});
    }
    hid_free_enumeration(list);
    return out;
  }

  std::unique_ptr<HidDevice> open(const HidDeviceInfo& info, std::string& error) override {
    init();
    hid_device* device = hid_open_path(info.path.c_str());
    if (!device) {
      error = error_of(nullptr);
      return nullptr;
    }
    return std::make_unique<HidapiDevice>(device, info);
  }

 private:
  // hid_init is not thread safe; later hidapi calls would call it implicitly, once per call site.
  void init() {
    std::call_once(init_once_, [] { hid_init(); });
  }
  std::once_flag init_once_;
};

}  // namespace

HidBackend& hidapi_backend() {
  static HidapiBackend backend;
  return backend;
}

std::unique_ptr<PoseSource> open_pose_source(const std::string& spec, const PoseSourceOptions& options) {
  return open_pose_source(spec, options, hidapi_backend(), steady_clock());
}

}  // namespace vrg::tracking
