// open_pose_source: from what the user names to a running pose source (docs/tracking.md, pose sources).
#include <algorithm>

#include "core/diagnostics.hpp"
#include "tracking/enumeration.hpp"
#include "tracking/live_pose_source.hpp"
#include "tracking/recording.hpp"
#include "tracking/replay_pose_source.hpp"
#include "tracking/tracker_spec.hpp"

namespace vrg::tracking {
namespace {

std::optional<RiftModel> model_of(const HidDeviceInfo& d) {
  return headset_model(d.vendor_id, d.product_id, d.interface_number);
}

// The devices the spec names, best first.
std::vector<HidDeviceInfo> candidates(const TrackerSpec& spec, HidBackend& backend) {
  std::vector<HidDeviceInfo> out;
  switch (spec.kind) {
    case TrackerSpec::Kind::automatic:
      for (const HidDeviceInfo& d : backend.enumerate(kOculusVendorId, 0))
        if (model_of(d)) out.push_back(d);
      break;
    case TrackerSpec::Kind::ids:
      out = backend.enumerate(spec.vendor_id, spec.product_id);
      // A known headset's IMU interface first (the CV1 has others).
      std::stable_partition(out.begin(), out.end(), [](const HidDeviceInfo& d) { return model_of(d).has_value(); });
      break;
    case TrackerSpec::Kind::path: {
      for (const HidDeviceInfo& d : backend.enumerate(0, 0))
        if (d.path == spec.file) out.push_back(d);
      if (out.empty()) out.push_back(HidDeviceInfo{spec.file});  // not enumerated: try it anyway
      break;
    }
    case TrackerSpec::Kind::replay: break;
  }
  return out;
}

std::string name_of(const HidDeviceInfo& d) {
  if (d.vendor_id == 0 && d.product_id == 0) return "the HID device at " + d.path;
  const std::optional<RiftModel> m = model_of(d);
  return std::string(m ? model_name(*m) : "HID device") + " " + ids_string(d.vendor_id, d.product_id) + " at " + d.path;
}

[[noreturn]] void fail_not_found(const TrackerSpec& spec, HidBackend& backend) {
  const std::vector<HidDeviceInfo> seen = backend.enumerate(0, 0);
  const std::vector<std::string> nodes = hidraw_nodes();
  if (spec.kind != TrackerSpec::Kind::ids) throw DeviceNotFound(no_headset_message(seen, nodes));
  throw DeviceNotFound("no HID device " + ids_string(spec.vendor_id, spec.product_id) + " found\n" +
                       devices_seen_text(seen, nodes) + access_advice());
}

std::unique_ptr<PoseSource> open_live(const TrackerSpec& spec, const PoseSourceOptions& options, HidBackend& backend,
                                      Clock& clock) {
  const std::vector<HidDeviceInfo> found = candidates(spec, backend);
  if (found.empty()) fail_not_found(spec, backend);
  std::string failures;
  for (const HidDeviceInfo& d : found) {
    std::string error;
    std::unique_ptr<HidDevice> device = backend.open(d, error);
    if (!device) {
      failures += "cannot open " + name_of(d) + ": " + error + "\n";
      continue;
    }
    const std::optional<RiftModel> model = model_of(d);
    const std::optional<SensorProtocol> protocol =
        model ? std::optional(protocol_of(*model)) : std::optional<SensorProtocol>();
    SourceInfo info;
    info.description = name_of(d);
    info.vendor_id = d.vendor_id;
    info.product_id = d.product_id;
    info.model = model;
    auto stream = std::make_unique<SensorStream>(std::move(device), protocol, clock, options.stream);
    return std::make_unique<LivePoseSource>(std::move(stream), protocol, std::move(info), options);
  }
  throw RuntimeFailure(failures + access_advice());
}

}  // namespace

std::unique_ptr<PoseSource> open_pose_source(const std::string& spec_text, const PoseSourceOptions& options,
                                             HidBackend& backend, Clock& clock) {
  const TrackerSpec spec = parse_tracker_spec(spec_text);
  if (spec.kind != TrackerSpec::Kind::replay) return open_live(spec, options, backend, clock);
  Recording recording = read_recording(spec.file);
  if (options.pace_replay) return std::make_unique<PacedReplayPoseSource>(std::move(recording), options, clock);
  return std::make_unique<ReplayPoseSource>(std::move(recording), options);
}

}  // namespace vrg::tracking
