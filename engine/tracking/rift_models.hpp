// The headsets the tracker knows (docs/tracking.md, devices; ids from OpenHMD's and ouvrt's Rift drivers) and the
// two sensor protocols they speak.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace vrg::tracking {

inline constexpr uint16_t kOculusVendorId = 0x2833;

enum class RiftModel { dk1, dk2, cv1 };

// DK1: sensor report 1 (u16 ms stamps, up to 3 samples), keep-alive report 8.
// DK2 and CV1: sensor report 11 (u32 µs stamps, up to 2 samples), keep-alive report 0x11.
enum class SensorProtocol { dk1, dk2 };

struct KnownHeadset {
  uint16_t vendor_id;
  uint16_t product_id;
  int interface_number;  // -1: any interface
  RiftModel model;
};

std::span<const KnownHeadset> known_headsets();

// The known headset this enumerated device is, if any (the CV1 only on its IMU interface, 0).
std::optional<RiftModel> headset_model(uint16_t vendor_id, uint16_t product_id, int interface_number);
// By ids alone (a recording's header has no interface).
std::optional<RiftModel> headset_model(uint16_t vendor_id, uint16_t product_id);

const char* model_name(RiftModel model);  // "Rift DK1", "Rift DK2", "Rift CV1"
SensorProtocol protocol_of(RiftModel model);
const char* protocol_name(SensorProtocol protocol);  // "DK1", "DK2/CV1"

// The protocol a sensor report id belongs to (1 or 11), for devices the user names by ids the table lacks.
std::optional<SensorProtocol> protocol_of_report_id(uint8_t report_id);

// "2833:0021"
std::string ids_string(uint16_t vendor_id, uint16_t product_id);
// A vendor or product id as 1 to 4 hex digits, either case; false (out untouched) for anything else.
bool parse_hex_id(std::string_view text, uint16_t& out);

// "Rift DK1 2833:0001, Rift DK2 2833:0021, ..." for messages.
std::string known_headsets_text();

}  // namespace vrg::tracking
