// Finding headsets (docs/tracking.md, devices and access): which enumerated HID devices are known headsets, whether
// each can be opened, and what to tell the user when none is found or opens.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tracking/hid_device.hpp"
#include "tracking/rift_features.hpp"
#include "tracking/rift_models.hpp"

namespace vrg::tracking {

struct ProbedDevice {
  HidDeviceInfo info;
  std::optional<RiftModel> model;
  bool opens = false;
  std::string open_error;
  std::optional<DisplayInfo> display;  // read when it opens
};

// Every enumerated known headset, each opened once (and closed) to see whether it can be.
std::vector<ProbedDevice> probe_headsets(HidBackend& backend);

// The /dev/hidraw* nodes present, sorted.
std::vector<std::string> hidraw_nodes(const std::string& dev_dir = "/dev");

// "/dev/hidraw0 046d:c52b interface 2 "USB Receiver""
std::string device_text(const HidDeviceInfo& d);

// How to grant access: the udev rule and the commands that install it.
std::string access_advice();

// "HID devices seen: ..." with every enumerated device and every hidraw node hidapi did not list, one a line.
std::string devices_seen_text(const std::vector<HidDeviceInfo>& seen, const std::vector<std::string>& nodes);

// When no known headset was found: what was looked for, every HID device and hidraw node seen, and access_advice().
std::string no_headset_message(const std::vector<HidDeviceInfo>& seen, const std::vector<std::string>& nodes);

}  // namespace vrg::tracking
