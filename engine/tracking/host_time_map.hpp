// Device time to host time (docs/tracking.md, time). A report reaches the host some time after its last sample was
// taken, never before, so host = device + offset with offset the smallest (read time - sample time) seen. The
// offset may creep up by drift_per_s for every second of device time, so it follows a device clock that runs slower
// than the host's; a faster one pulls the minimum down by itself.
#pragma once

#include <optional>

namespace vrg::tracking {

class HostTimeMap {
 public:
  explicit HostTimeMap(double drift_per_s = 1e-4) : drift_per_s_(drift_per_s) {}

  void observe(double device_time_s, double host_time_s);
  double to_host(double device_time_s) const { return device_time_s + offset_s_.value_or(0.0); }
  void reset() { offset_s_.reset(); }

 private:
  double drift_per_s_;
  std::optional<double> offset_s_;
  double last_device_s_ = 0;
};

}  // namespace vrg::tracking
