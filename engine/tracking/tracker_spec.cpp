#include "tracking/tracker_spec.hpp"

#include "core/diagnostics.hpp"
#include "core/spelling.hpp"
#include "tracking/rift_models.hpp"

namespace vrg::tracking {

TrackerSpec parse_tracker_spec(const std::string& spec) {
  TrackerSpec out;
  if (spec == "auto") return out;
  if (spec.rfind("replay:", 0) == 0 && spec.size() > 7) {
    out.kind = TrackerSpec::Kind::replay;
    out.file = spec.substr(7);
    return out;
  }
  if (!spec.empty() && spec.front() == '/') {
    out.kind = TrackerSpec::Kind::path;
    out.file = spec;
    return out;
  }
  const size_t colon = spec.find(':');
  if (colon != std::string::npos && parse_hex_id(std::string_view(spec).substr(0, colon), out.vendor_id) &&
      parse_hex_id(std::string_view(spec).substr(colon + 1), out.product_id)) {
    out.kind = TrackerSpec::Kind::ids;
    return out;
  }
  throw InputError("tracker '" + spec + "': expected auto, replay:FILE, VID:PID in hex (such as 2833:0021) or a " +
                   "hidraw path (such as /dev/hidraw0)" + did_you_mean(spec, {"auto", "replay:"}));
}

}  // namespace vrg::tracking
