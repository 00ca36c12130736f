// `vrgraph optics PROFILE [--set display.KEY=V]... [--json]`: everything a display or headset profile implies.
#pragma once

#include <string>
#include <vector>

namespace vrg::tool {

// `sets` are display.KEY=VALUE (or KEY=VALUE). Throws vrg::InputError with every problem (exit status 2).
int cmd_optics(const std::string& profile, const std::vector<std::string>& sets, bool json,
               const std::vector<std::string>& config_dirs);

}  // namespace vrg::tool
