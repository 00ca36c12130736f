// The device seam: what the tracker needs of a HID device (docs/tracking.md, devices). hidapi implements it for
// real headsets (hidapi_device.hpp, its own library target); RecordedDevice implements it for tests and replay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vrg::tracking {

struct HidDeviceInfo {
  std::string path;  // hidraw backend: /dev/hidrawN
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  int interface_number = -1;  // -1 when the bus has none
  std::string product;        // the product string, possibly empty
  std::string serial;
};

enum class HidReadStatus { report, timeout, disconnected };

struct HidRead {
  HidReadStatus status = HidReadStatus::timeout;
  size_t size = 0;  // bytes of the report, report id first, when status is report
};

class HidDevice {
 public:
  virtual ~HidDevice() = default;
  // Waits up to timeout_ms for one input report. A read error is reported as disconnected, with the reason in
  // last_error(): on hidraw that is what an unplugged device gives.
  virtual HidRead read(std::span<uint8_t> buffer, int timeout_ms) = 0;
  // Reads feature report report_id into buffer (report id in byte 0): the byte count, or nullopt when the device
  // has no such report or the request failed.
  virtual std::optional<size_t> get_feature_report(uint8_t report_id, std::span<uint8_t> buffer) = 0;
  // Sends a feature report, report id in byte 0; false on failure (see last_error()).
  virtual bool send_feature_report(std::span<const uint8_t> report) = 0;
  virtual std::string last_error() const = 0;
  virtual void close() = 0;
  virtual const HidDeviceInfo& info() const = 0;
};

// Enumeration and opening: hidapi for real devices, fakes in tests.
class HidBackend {
 public:
  virtual ~HidBackend() = default;
  // Every device with these ids; 0 matches any.
  virtual std::vector<HidDeviceInfo> enumerate(uint16_t vendor_id, uint16_t product_id) = 0;
  // nullptr with the reason in error when the node cannot be opened.
  virtual std::unique_ptr<HidDevice> open(const HidDeviceInfo& info, std::string& error) = 0;
};

}  // namespace vrg::tracking
