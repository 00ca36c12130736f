// HID devices through hidapi (its hidraw backend on Linux). The only code that calls hidapi: it lives in the
// vrg_tracking_hidapi library so tests can link a scripted implementation of the hidapi C functions instead.
#pragma once

#include <memory>
#include <string>

#include "tracking/hid_device.hpp"
#include "tracking/pose_source.hpp"

namespace vrg::tracking {

// The process-wide hidapi backend (hid_init on first use).
HidBackend& hidapi_backend();

// open_pose_source over hidapi and the steady clock: what the tools call.
std::unique_ptr<PoseSource> open_pose_source(const std::string& spec, const PoseSourceOptions& options = {});

}  // namespace vrg::tracking
