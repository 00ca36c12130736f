#include "tracking/rift_models.hpp"

#include <array>
#include <charconv>
#include <cstdio>

namespace vrg::tracking {

namespace {
constexpr std::array<KnownHeadset, 4> kHeadsets = {{
    {kOculusVendorId, 0x0001, -1, RiftModel::dk1},
    {kOculusVendorId, 0x0021, -1, RiftModel::dk2},
    {kOculusVendorId, 0x2021, -1, RiftModel::dk2},
    {kOculusVendorId, 0x0031, 0, RiftModel::cv1},  // its other interfaces carry the radio and the touch controllers
}};
}  // namespace

std::span<const KnownHeadset> known_headsets() { return kHeadsets; }

std::optional<RiftModel> headset_model(uint16_t vendor_id, uint16_t product_id, int interface_number) {
  for (const KnownHeadset& h : kHeadsets)
    if (h.vendor_id == vendor_id && h.product_id == product_id &&
        (h.interface_number < 0 || h.interface_number == interface_number))
      return h.model;
  return std::nullopt;
}

std::optional<RiftModel> headset_model(uint16_t vendor_id, uint16_t product_id) {
  for (const KnownHeadset& h : kHeadsets)
    if (h.vendor_id == vendor_id && h.product_id == product_id) return h.model;
  return std::nullopt;
}

const char* model_name(RiftModel model) {
  switch (model) {
    case RiftModel::dk1: return "Rift DK1";
    case RiftModel::dk2: return "Rift DK2";
    case RiftModel::cv1: return "Rift CV1";
  }
  return "Rift";
}

SensorProtocol protocol_of(RiftModel model) { return model == RiftModel::dk1 ? SensorProtocol::dk1 : SensorProtocol::dk2; }

const char* protocol_name(SensorProtocol protocol) { return protocol == SensorProtocol::dk1 ? "DK1" : "DK2/CV1"; }

std::optional<SensorProtocol> protocol_of_report_id(uint8_t report_id) {
  if (report_id == 1) return SensorProtocol::dk1;
  if (report_id == 11) return SensorProtocol::dk2;
  return std::nullopt;
}

std::string ids_string(uint16_t vendor_id, uint16_t product_id) {
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", vendor_id, product_id);
  return text;
}

bool parse_hex_id(std::string_view text, uint16_t& out) {
  if (text.empty() || text.size() > 4) return false;
  unsigned v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, 16);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  out = uint16_t(v);
  return true;
}

std::string known_headsets_text() {
  std::string out;
  for (const KnownHeadset& h : kHeadsets) {
    if (!out.empty()) out += ", ";
    out += std::string(model_name(h.model)) + " " + ids_string(h.vendor_id, h.product_id);
    if (h.interface_number >= 0) out += " interface " + std::to_string(h.interface_number);
  }
  return out;
}

}  // namespace vrg::tracking
