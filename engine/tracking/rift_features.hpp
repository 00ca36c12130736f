// Rift feature reports (docs/tracking.md, feature reports): the keep-alive that keeps the sensor streaming, the
// sensor configuration (its coordinate frame) and the display info a headset describes its panel with.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tracking/hid_device.hpp"
#include "tracking/rift_models.hpp"

namespace vrg::tracking {

inline constexpr uint8_t kFeatureSensorConfig = 2;
inline constexpr uint8_t kFeatureDisplayInfo = 9;
inline constexpr uint8_t kFeatureKeepAliveDk1 = 8;
inline constexpr uint8_t kFeatureKeepAliveDk2 = 0x11;
inline constexpr int kKeepAliveInterval_ms = 10000;

// DK1: [8, 0, 0, interval lo, hi]; DK2/CV1: [0x11, 0, 0, 0x0b, interval lo, hi].
std::vector<uint8_t> keep_alive_report(SensorProtocol protocol, int interval_ms = kKeepAliveInterval_ms);

// Report 2: [0] id, [1..2] command id, [3] flags, [4] packet interval, [5..6] keep-alive interval (DK1) or sample
// rate (DK2/CV1), 7 or 8 bytes.
struct SensorConfig {
  uint16_t command_id = 0;
  uint8_t flags = 0;
  uint8_t packet_interval = 0;
  uint16_t interval = 0;
};
inline constexpr uint8_t kConfigUseCalibration = 0x04;
inline constexpr uint8_t kConfigAutoCalibration = 0x08;
inline constexpr uint8_t kConfigSensorCoordinates = 0x40;  // set: raw sensor axes; clear: the head frame
std::optional<SensorConfig> parse_sensor_config(std::span<const uint8_t> bytes);
std::vector<uint8_t> encode_sensor_config(const SensorConfig& config);

// Report 9, 56 or 57 bytes: [3] distortion type, [4..7] resolution u16 x2, [8..31] six fixed-point lengths in µm
// (panel width and height, vertical centre, lens separation, eye-to-screen for each eye), [32..55] six floats.
struct DisplayInfo {
  uint8_t distortion_type = 0;
  uint16_t width_px = 0, height_px = 0;
  double width_mm = 0, height_mm = 0, vertical_center_mm = 0, lens_separation_mm = 0;
  std::array<double, 2> eye_to_screen_mm{};
  std::array<float, 6> distortion{};
};
std::optional<DisplayInfo> parse_display_info(std::span<const uint8_t> bytes);
std::string display_info_text(const DisplayInfo& d);  // "1280x800 panel, 149.76 x 93.60 mm, lenses 63.50 mm apart"

struct DeviceFeatures {
  std::optional<SensorConfig> config;
  std::optional<DisplayInfo> display;
  bool switched_to_head_frame = false;  // the config reported raw sensor axes and was sent back without them
};

// Reads the config and display info where the device has them. With set_head_frame, a config in raw sensor axes
// is sent back with the head frame and calibration on, as OpenHMD does, so the axes are those docs/tracking.md
// describes.
DeviceFeatures read_device_features(HidDevice& device, bool set_head_frame);

}  // namespace vrg::tracking
