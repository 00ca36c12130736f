#include "tracking/rift_features.hpp"

#include <algorithm>
#include <cstring>

#include "core/text.hpp"
#include "tracking/little_endian.hpp"

namespace vrg::tracking {
namespace {

double micrometres_to_mm(uint32_t v) { return double(v) * 1e-3; }

}  // namespace

std::vector<uint8_t> keep_alive_report(SensorProtocol protocol, int interval_ms) {
  const uint8_t lo = uint8_t(interval_ms & 0xff), hi = uint8_t((interval_ms >> 8) & 0xff);
  if (protocol == SensorProtocol::dk1) return {kFeatureKeepAliveDk1, 0, 0, lo, hi};
  return {kFeatureKeepAliveDk2, 0, 0, 0x0b, lo, hi};
}

std::optional<SensorConfig> parse_sensor_config(std::span<const uint8_t> b) {
  if ((b.size() != 7 && b.size() != 8) || b[0] != kFeatureSensorConfig) return std::nullopt;
  return SensorConfig{read_u16(b, 1), b[3], b[4], read_u16(b, 5)};
}

std::vector<uint8_t> encode_sensor_config(const SensorConfig& c) {
  return {kFeatureSensorConfig, uint8_t(c.command_id & 0xff), uint8_t(c.command_id >> 8), c.flags,
          c.packet_interval,    uint8_t(c.interval & 0xff),   uint8_t(c.interval >> 8)};
}

std::optional<DisplayInfo> parse_display_info(std::span<const uint8_t> b) {
  if ((b.size() != 56 && b.size() != 57) || b[0] != kFeatureDisplayInfo) return std::nullopt;
  DisplayInfo d;
  d.distortion_type = b[3];
  d.width_px = read_u16(b, 4);
  d.height_px = read_u16(b, 6);
  d.width_mm = micrometres_to_mm(read_u32(b, 8));
  d.height_mm = micrometres_to_mm(read_u32(b, 12));
  d.vertical_center_mm = micrometres_to_mm(read_u32(b, 16));
  d.lens_separation_mm = micrometres_to_mm(read_u32(b, 20));
  d.eye_to_screen_mm = {micrometres_to_mm(read_u32(b, 24)), micrometres_to_mm(read_u32(b, 28))};
  for (size_t i = 0; i < 6; ++i) {
    const uint32_t bits = read_u32(b, 32 + 4 * i);
    std::memcpy(&d.distortion[i], &bits, sizeof bits);
  }
  return d;
}

std::string display_info_text(const DisplayInfo& d) {
  return std::to_string(d.width_px) + "x" + std::to_string(d.height_px) + " panel, " + fixed(d.width_mm, 2) + " x " +
         fixed(d.height_mm, 2) + " mm, lenses " + fixed(d.lens_separation_mm, 2) + " mm apart";
}

DeviceFeatures read_device_features(HidDevice& device, bool set_head_frame) {
  DeviceFeatures out;
  std::array<uint8_t, 256> buffer{};
  if (std::optional<size_t> n = device.get_feature_report(kFeatureSensorConfig, buffer))
    out.config = parse_sensor_config(std::span(buffer).first(std::min(*n, buffer.size())));
  if (std::optional<size_t> n = device.get_feature_report(kFeatureDisplayInfo, buffer))
    out.display = parse_display_info(std::span(buffer).first(std::min(*n, buffer.size())));
  if (set_head_frame && out.config && (out.config->flags & kConfigSensorCoordinates)) {
    SensorConfig c = *out.config;
    c.flags = uint8_t((c.flags & ~kConfigSensorCoordinates) | kConfigUseCalibration | kConfigAutoCalibration);
    if (device.send_feature_report(encode_sensor_config(c))) {
      out.config = c;
      out.switched_to_head_frame = true;
    }
  }
  return out;
}

}  // namespace vrg::tracking
