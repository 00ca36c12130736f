// What the user names as a tracker (docs/tracking.md, pose sources): "auto", "replay:FILE", "VID:PID" in hex, or a
// hidraw path.
#pragma once

#include <cstdint>
#include <string>

namespace vrg::tracking {

struct TrackerSpec {
  enum class Kind { automatic, replay, ids, path };
  Kind kind = Kind::automatic;
  std::string file;  // replay: the recording; path: the device node
  uint16_t vendor_id = 0, product_id = 0;
};

// Throws vrg::InputError naming the spec and the accepted forms.
TrackerSpec parse_tracker_spec(const std::string& spec);

}  // namespace vrg::tracking
