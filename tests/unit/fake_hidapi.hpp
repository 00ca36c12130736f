// A scripted stand-in for the hidapi C library (the test machines have no /dev/hidraw nodes). The tracking
// tests link it instead of libhidapi, so engine/tracking/hidapi_device.cpp runs unchanged against scripted
// enumeration, reads, timeouts, disconnects and failures.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vrg::test::fake_hid {

struct Read {
  enum class Kind { report, timeout, error } kind = Kind::report;
  std::vector<uint8_t> bytes;
  static Read report(std::vector<uint8_t> b) { return {Kind::report, std::move(b)}; }
  static Read timeout() { return {Kind::timeout, {}}; }
  static Read error() { return {Kind::error, {}}; }  // what an unplugged hidraw device gives
};

inline const std::string kFailWithoutReason = "<no reason>";

struct Device {
  std::string path;
  uint16_t vendor_id = 0, product_id = 0;
  int interface_number = 0;
  std::string product;
  std::string open_error;  // non-empty: hid_open_path fails with this reason (kFailWithoutReason: with none)
  std::map<uint8_t, std::vector<uint8_t>> feature_reports;
  bool fail_sends = false;
};

// Forgets every device and handle.
void reset();
void add_device(const Device& device);
// Queues reads for the device at path; once they run out, reads time out.
void push_reads(const std::string& path, const std::vector<Read>& reads);
// Removes the device: open handles fail their reads, enumeration no longer lists it.
void unplug(const std::string& path);

std::vector<std::vector<uint8_t>> sent_feature_reports(const std::string& path);
int open_handles(const std::string& path);
int reads_left(const std::string& path);

}  // namespace vrg::test::fake_hid
