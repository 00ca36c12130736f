#include "tracking/enumeration.hpp"

#include <algorithm>
#include <filesystem>

namespace vrg::tracking {

std::vector<ProbedDevice> probe_headsets(HidBackend& backend) {
  std::vector<ProbedDevice> out;
  for (const HidDeviceInfo& info : backend.enumerate(kOculusVendorId, 0)) {
    ProbedDevice p;
    p.info = info;
    p.model = headset_model(info.vendor_id, info.product_id, info.interface_number);
    if (!p.model) continue;
    if (std::unique_ptr<HidDevice> device = backend.open(info, p.open_error)) {
      p.opens = true;
      p.display = read_device_features(*device, false).display;
      device->close();
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::string> hidraw_nodes(const std::string& dev_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dev_dir, ec))
    if (entry.path().filename().string().rfind("hidraw", 0) == 0) out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string device_text(const HidDeviceInfo& d) {
  std::string out = d.path + " " + ids_string(d.vendor_id, d.product_id);
  if (d.interface_number >= 0) out += " interface " + std::to_string(d.interface_number);
  if (!d.product.empty()) out += " \"" + d.product + "\"";
  return out;
}

std::string access_advice() {
  return "a headset's /dev/hidraw node must be readable and writable by you: install the udev rule "
         "configs/udev/70-vrgraph-hmd.rules (sudo cp configs/udev/70-vrgraph-hmd.rules /etc/udev/rules.d/ && "
         "sudo udevadm control --reload-rules && sudo udevadm trigger), then plug the headset in again "
         "(docs/tracking.md)";
}

std::string devices_seen_text(const std::vector<HidDeviceInfo>& seen, const std::vector<std::string>& nodes) {
  std::vector<std::string> listed;
  for (const HidDeviceInfo& d : seen) listed.push_back(device_text(d));
  for (const std::string& node : nodes)
    if (std::none_of(seen.begin(), seen.end(), [&](const HidDeviceInfo& d) { return d.path == node; }))
      listed.push_back(node + " (not enumerated)");
  if (listed.empty()) return "HID devices seen: none, and there are no /dev/hidraw* nodes\n";
  std::string out = "HID devices seen (" + std::to_string(listed.size()) + "):\n";
  for (const std::string& l : listed) out += "  " + l + "\n";
  return out;
}

std::string no_headset_message(const std::vector<HidDeviceInfo>& seen, const std::vector<std::string>& nodes) {
  return "no headset found (looked for " + known_headsets_text() + ")\n" + devices_seen_text(seen, nodes) +
         access_advice();
}

}  // namespace vrg::tracking
