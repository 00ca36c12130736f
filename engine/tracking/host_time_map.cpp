#include "tracking/host_time_map.hpp"

#include <algorithm>

namespace vrg::tracking {

void HostTimeMap::observe(double device_time_s, double host_time_s) {
  const double seen = host_time_s - device_time_s;
  if (!offset_s_) {
    offset_s_ = seen;
  } else {
    const double creep = drift_per_s_ * std::max(0.0, device_time_s - last_device_s_);
    offset_s_ = std::min(*offset_s_ + creep, seen);
  }
  last_device_s_ = device_time_s;
}

}  // namespace vrg::tracking
