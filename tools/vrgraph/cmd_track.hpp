// `vrgraph track [--list | --record FILE --seconds S | --replay FILE] [--poses FILE.csv] [--predict MS] [--json]`:
// the headset tracker over HID (docs/tracking.md).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace vrg::tool {

struct TrackArgs {
  bool list = false;
  std::string tracker = "auto";  // auto, VID:PID or a hidraw path
  std::string record;            // write the reports read to this recording
  std::string replay;            // read them from this recording instead of a device
  std::string poses;             // write t_s,qw,qx,qy,qz per sample
  double seconds = 0;            // 0: a live device for 10 s, a replay to its end
  double predict_ms = 0;
  bool json = false;
};

void add_track_options(CLI::App* cmd, TrackArgs& args);
int cmd_track(const TrackArgs& args);

}  // namespace vrg::tool
