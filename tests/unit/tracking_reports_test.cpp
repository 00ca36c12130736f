// Rift sensor reports: every field of hand-built DK1 and DK2 reports, the 21-bit packing, timestamp unwrapping and
// each class of rejected report (docs/tracking.md, report layouts and rejections).
#include <catch2/catch.hpp>

#include <vector>

#include "tracking/packed_vector.hpp"
#include "tracking/rift_features.hpp"
#include "tracking/rift_reports.hpp"
#include "tracking/sensor_decoder.hpp"
#include "tracking/timestamp_unwrap.hpp"
#include "tracking_synthetic.hpp"

using namespace vrg::tracking;

namespace {

// Three packed vectors, worked out from the layout: x in bits 63..43, y in 42..22, z in 21..1 of a big-endian word.
// (1, -1, -2^20): x = 0x000001, y = 0x1fffff, z = 0x100000 -> 0x00000fffffe00000.
constexpr uint8_t kVecA[8] = {0x00, 0x00, 0x0f, 0xff, 0xff, 0xe0, 0x00, 0x00};
// (2^20 - 1, 0, 12345): 0x0fffff << 43 | 0x3039 << 1 -> 0x7ffff80000006072.
constexpr uint8_t kVecB[8] = {0x7f, 0xff, 0xf8, 0x00, 0x00, 0x00, 0x60, 0x72};
// (-98066, 500000, -2): 0x1e0eee << 43 | 0x07a120 << 22 | 0x1ffffe << 1 -> 0xf40771e8483ffffc.
constexpr uint8_t kVecC[8] = {0xf4, 0x07, 0x71, 0xe8, 0x48, 0x3f, 0xff, 0xfc};
// (0, -31416, 7): 0x1f8548 << 22 | 7 << 1 -> 0x000007e15200000e.
constexpr uint8_t kVecD[8] = {0x00, 0x00, 0x07, 0xe1, 0x52, 0x00, 0x00, 0x0e};

void put(std::vector<uint8_t>& b, size_t at, const uint8_t (&v)[8]) { std::copy(v, v + 8, b.begin() + long(at)); }

std::vector<uint8_t> hand_built_dk1() {
  std::vector<uint8_t> b(64, 0);
  b[0] = 0x01;
  b[1] = 2;                      // two samples
  b[2] = 0x34, b[3] = 0x12;      // timestamp 0x1234 = 4660 ms
  b[4] = 0x07, b[5] = 0x00;      // last command id 7
  b[6] = 0x2e, b[7] = 0xfb;      // temperature 0xfb2e = -1234: -12.34 °C
  put(b, 8, kVecA), put(b, 16, kVecB);   // sample 0: accel, gyro
  put(b, 24, kVecC), put(b, 32, kVecD);  // sample 1
  std::fill(b.begin() + 40, b.begin() + 56, 0xaa);  // the unused third slot: must be ignored
  b[56] = 0xd4, b[57] = 0xfe;  // magnetometer x = -300
  b[58] = 0xd0, b[59] = 0x07;  // y = 2000
  b[60] = 0xff, b[61] = 0xff;  // z = -1
  return b;
}

std::vector<uint8_t> hand_built_dk2() {
  std::vector<uint8_t> b(64, 0);
  b[0] = 0x0b;
  b[1] = 0x34, b[2] = 0x12;  // echo 0x1234
  b[3] = 2;                  // two samples
  b[4] = 0xfe, b[5] = 0xff;  // 65534 samples before this report
  b[6] = 0xea, b[7] = 0x0b;  // 3050: 30.50 °C
  b[8] = 0x18, b[9] = 0xfc, b[10] = 0xff, b[11] = 0xff;  // timestamp 0xfffffc18 = 4294966296 µs
  put(b, 12, kVecC), put(b, 20, kVecA);
  put(b, 28, kVecD), put(b, 36, kVecB);
  b[44] = 0xd2, b[45] = 0x04;  // magnetometer x = 1234
  b[46] = 0xd2, b[47] = 0xe9;  // y = 0xe9d2 = -5678
  b[50] = 0x02, b[51] = 0x01;  // frame count 0x0102
  b[52] = 0x0d, b[53] = 0x0c, b[54] = 0x0b, b[55] = 0x0a;  // frame timestamp 0x0a0b0c0d
  b[56] = 0x42;                // frame id
  b[57] = 0x07;                // LED pattern phase
  b[58] = 0x04, b[59] = 0x03;  // exposure count 0x0304
  b[60] = 0x44, b[61] = 0x33, b[62] = 0x22, b[63] = 0x11;  // exposure timestamp 0x11223344
  return b;
}

std::vector<uint8_t> dk2_with_stamp(uint32_t stamp_us, int count = 2) {
  std::vector<uint8_t> b = hand_built_dk2();
  b[3] = uint8_t(count);
  b[8] = uint8_t(stamp_us), b[9] = uint8_t(stamp_us >> 8), b[10] = uint8_t(stamp_us >> 16), b[11] = uint8_t(stamp_us >> 24);
  return b;
}

std::vector<uint8_t> dk1_with_stamp(uint16_t stamp_ms, int count = 2) {
  std::vector<uint8_t> b = hand_built_dk1();
  b[1] = uint8_t(count);
  b[2] = uint8_t(stamp_ms), b[3] = uint8_t(stamp_ms >> 8);
  return b;
}

}  // namespace

TEST_CASE("packed vectors decode to their 21-bit two's-complement values") {
  CHECK(unpack_vector21(kVecA) == glm::i32vec3(1, -1, -1048576));
  CHECK(unpack_vector21(kVecB) == glm::i32vec3(1048575, 0, 12345));
  CHECK(unpack_vector21(kVecC) == glm::i32vec3(-98066, 500000, -2));
  CHECK(unpack_vector21(kVecD) == glm::i32vec3(0, -31416, 7));
  // The test encoder packs the same way.
  uint8_t packed[8];
  vrg::test::pack21(-98066, 500000, -2, packed);
  CHECK(std::equal(packed, packed + 8, kVecC));
}

TEST_CASE("every field of a hand-built DK1 report decodes to its value") {
  const std::vector<uint8_t> b = hand_built_dk1();
  for (size_t size : {size_t(64), size_t(62)}) {
    const ParsedReport p = parse_dk1_report(std::span(b).first(size));
    REQUIRE(p.ok());
    const SensorReport& r = *p.report;
    CHECK(r.protocol == SensorProtocol::dk1);
    CHECK(r.reported_samples == 2);
    CHECK(r.sample_count == 2);
    CHECK(r.timestamp == 4660);
    CHECK(r.command_id == 7);
    CHECK(r.temperature_c() == Approx(-12.34));
    CHECK(r.accel_m_s2(0).x == Approx(1e-4));
    CHECK(r.accel_m_s2(0).y == Approx(-1e-4));
    CHECK(r.accel_m_s2(0).z == Approx(-104.8576));
    CHECK(r.gyro_rad_s(0).x == Approx(104.8575));
    CHECK(r.gyro_rad_s(0).y == 0);
    CHECK(r.gyro_rad_s(0).z == Approx(1.2345));
    CHECK(r.accel_m_s2(1).x == Approx(-9.8066));
    CHECK(r.accel_m_s2(1).y == Approx(50.0));
    CHECK(r.accel_m_s2(1).z == Approx(-2e-4));
    CHECK(r.gyro_rad_s(1).y == Approx(-3.1416));
    CHECK(r.gyro_rad_s(1).z == Approx(7e-4));
    CHECK(r.samples[2].accel == glm::i32vec3(0));  // the third slot is not read
    CHECK(r.magnetometer_gauss().x == Approx(-0.03));
    CHECK(r.magnetometer_gauss().y == Approx(0.2));
    CHECK(r.magnetometer_gauss().z == Approx(-1e-4));
  }
}

TEST_CASE("every field of a hand-built DK2 report decodes to its value") {
  const ParsedReport p = parse_dk2_report(hand_built_dk2());
  REQUIRE(p.ok());
  const SensorReport& r = *p.report;
  CHECK(r.protocol == SensorProtocol::dk2);
  CHECK(r.command_id == 0x1234);
  CHECK(r.sample_count == 2);
  CHECK(r.total_samples == 65534);
  CHECK(r.temperature_c() == Approx(30.5));
  CHECK(r.timestamp == 4294966296u);
  CHECK(r.samples[0].accel == glm::i32vec3(-98066, 500000, -2));
  CHECK(r.samples[0].gyro == glm::i32vec3(1, -1, -1048576));
  CHECK(r.samples[1].accel == glm::i32vec3(0, -31416, 7));
  CHECK(r.samples[1].gyro == glm::i32vec3(1048575, 0, 12345));
  CHECK(r.magnetometer_raw == glm::i16vec3(1234, -5678, 0));
  CHECK(r.frame_count == 0x0102);
  CHECK(r.frame_timestamp == 0x0a0b0c0du);
  CHECK(r.frame_id == 0x42);
  CHECK(r.led_pattern_phase == 7);
  CHECK(r.exposure_count == 0x0304);
  CHECK(r.exposure_timestamp == 0x11223344u);
}

TEST_CASE("a sample count above the slots is clamped and the rest counted as lost") {
  const ParsedReport p = parse_dk1_report(dk1_with_stamp(100, 5));
  REQUIRE(p.ok());
  CHECK(p.report->reported_samples == 5);
  CHECK(p.report->sample_count == 3);
  SensorDecoder d(SensorProtocol::dk2);
  const DecodedReport r = d.decode(dk2_with_stamp(5000, 4));
  REQUIRE(r.ok());
  CHECK(r.sample_count == 2);
  CHECK(r.lost_samples == 2);
  CHECK(d.stats().lost_samples == 2);
}

TEST_CASE("each malformed report is rejected with its reason") {
  struct Case {
    std::vector<uint8_t> bytes;
    SensorProtocol protocol;
    RejectReason reason;
    std::string detail;
  };
  std::vector<uint8_t> zero_count = hand_built_dk1();
  zero_count[1] = 0;
  std::vector<uint8_t> zero_count_dk2 = hand_built_dk2();
  zero_count_dk2[3] = 0;
  std::vector<uint8_t> wrong_id = hand_built_dk2();
  wrong_id[0] = 12;
  std::vector<uint8_t> all_zero(64, 0);
  all_zero[0] = 11;
  std::vector<uint8_t> short_dk2 = hand_built_dk2();
  short_dk2.resize(63);
  std::vector<uint8_t> long_dk1 = hand_built_dk1();
  long_dk1.resize(63);
  const std::vector<Case> cases = {
      {wrong_id, SensorProtocol::dk2, RejectReason::wrong_report_id, "report id 12, expected 11 (DK2/CV1 sensor report)"},
      {hand_built_dk2(), SensorProtocol::dk1, RejectReason::wrong_report_id, "report id 11, expected 1 (DK1 sensor report)"},
      {short_dk2, SensorProtocol::dk2, RejectReason::wrong_length, "63 bytes, expected 64"},
      {long_dk1, SensorProtocol::dk1, RejectReason::wrong_length, "63 bytes, expected 62 or 64"},
      {{}, SensorProtocol::dk2, RejectReason::wrong_length, "empty report"},
      {zero_count, SensorProtocol::dk1, RejectReason::sample_count, "sample count 0 (a DK1 report carries 1 to 3 samples)"},
      {zero_count_dk2, SensorProtocol::dk2, RejectReason::sample_count,
       "sample count 0 (a DK2/CV1 report carries 1 to 2 samples)"},
      {all_zero, SensorProtocol::dk2, RejectReason::all_zero, "every byte after the report id is zero"},
      {std::vector<uint8_t>(64, 0), SensorProtocol::dk1, RejectReason::all_zero, "every byte after the report id is zero"},
  };
  for (const Case& c : cases) {
    INFO(c.detail);
    const ParsedReport p = parse_sensor_report(c.protocol, c.bytes);
    REQUIRE_FALSE(p.ok());
    CHECK(p.rejection.reason == c.reason);
    CHECK(p.rejection.detail == c.detail);
    SensorDecoder d(c.protocol);
    CHECK_FALSE(d.decode(c.bytes).ok());
    CHECK(d.stats().rejected[size_t(c.reason)] == 1);
    CHECK(d.stats().samples == 0);
  }
  CHECK(std::string(reject_reason_name(RejectReason::timestamp_jump)) == "timestamp_jump");
}

TEST_CASE("a timestamp that goes back, repeats or jumps more than a second is rejected and counted") {
  SensorDecoder d(SensorProtocol::dk2);
  REQUIRE(d.decode(dk2_with_stamp(100000)).ok());
  const DecodedReport back = d.decode(dk2_with_stamp(95000));
  REQUIRE(back.rejection);
  CHECK(back.rejection->reason == RejectReason::timestamp_backwards);
  CHECK(back.rejection->detail == "the timestamp goes back 5.000 ms");
  const DecodedReport same = d.decode(dk2_with_stamp(100000));
  REQUIRE(same.rejection);
  CHECK(same.rejection->detail == "the timestamp repeats the previous report's");
  const DecodedReport jump = d.decode(dk2_with_stamp(1600000));
  REQUIRE(jump.rejection);
  CHECK(jump.rejection->reason == RejectReason::timestamp_jump);
  CHECK(jump.rejection->detail == "the timestamp jumps 1500.000 ms ahead (more than 1000 ms)");
  // The rejected stamps left the clock alone: 2 ms after the accepted one is fine.
  const DecodedReport next = d.decode(dk2_with_stamp(102000));
  REQUIRE(next.ok());
  CHECK(next.last_time_s() == Approx(0.102));
  CHECK(d.stats().rejected[size_t(RejectReason::timestamp_backwards)] == 2);
  CHECK(d.stats().rejected[size_t(RejectReason::timestamp_jump)] == 1);
  CHECK(d.stats().rejected_total() == 3);
  CHECK(d.stats().samples == 4);
}

TEST_CASE("a device clock that restarted is followed again after eight rejected reports") {
  SensorDecoder d(SensorProtocol::dk2);
  REQUIRE(d.decode(dk2_with_stamp(500000000)).ok());
  for (int i = 0; i < 7; ++i) REQUIRE_FALSE(d.decode(dk2_with_stamp(uint32_t(2000 + 2000 * i))).ok());
  const DecodedReport r = d.decode(dk2_with_stamp(16000));
  REQUIRE(r.ok());
  CHECK(r.resynced);
  CHECK(r.last_time_s() == Approx(0.016));
  CHECK(d.stats().resyncs == 1);
  REQUIRE(d.decode(dk2_with_stamp(18000)).ok());
}

TEST_CASE("u16 and u32 timestamps unwrap across their wrap-around") {
  TimestampUnwrapper u16(16);
  CHECK(u16.accept(65530) == 65530);
  CHECK(u16.difference(4) == 10);
  CHECK(u16.accept(4) == 65540);
  // A second wrap, each step under half the range; a stamp 5 behind goes back.
  CHECK(u16.accept(30000) == 65536 + 30000);
  CHECK(u16.accept(60000) == 65536 + 60000);
  CHECK(u16.accept(10) == 2 * 65536 + 10);
  CHECK(u16.difference(5) == -5);
  TimestampUnwrapper u32(32);
  CHECK(u32.accept(0xffffff00u) == 4294967040);
  CHECK(u32.difference(0x100) == 512);
  CHECK(u32.accept(0x100) == 4294967552);
  CHECK(u32.difference(0xffffff00u) == -512);
}

TEST_CASE("each sample gets its own time, the first of n being n - 1 ms older, across both wrap-arounds") {
  SECTION("DK1, u16 milliseconds") {
    SensorDecoder d(SensorProtocol::dk1);
    const DecodedReport a = d.decode(dk1_with_stamp(65535, 2));
    REQUIRE(a.ok());
    CHECK(a.samples[0].device_time_s == Approx(65.534));
    CHECK(a.samples[1].device_time_s == Approx(65.535));
    const DecodedReport b = d.decode(dk1_with_stamp(2, 3));
    REQUIRE(b.ok());
    CHECK(b.sample_count == 3);
    CHECK(b.samples[0].device_time_s == Approx(65.536));
    CHECK(b.samples[2].device_time_s == Approx(65.538));
  }
  SECTION("DK2/CV1, u32 microseconds") {
    SensorDecoder d(SensorProtocol::dk2);
    const DecodedReport a = d.decode(dk2_with_stamp(0xfffff830u));  // 2000 µs before the wrap
    REQUIRE(a.ok());
    const DecodedReport b = d.decode(dk2_with_stamp(0));
    REQUIRE(b.ok());
    CHECK(b.samples[1].device_time_s - a.samples[1].device_time_s == Approx(0.002).epsilon(1e-9));
    CHECK(b.samples[1].device_time_s - b.samples[0].device_time_s == Approx(0.001).epsilon(1e-9));
  }
}

TEST_CASE("a device of unknown ids takes its protocol from its first sensor report") {
  SensorDecoder d(std::nullopt);
  const DecodedReport empty = d.decode({});
  REQUIRE(empty.rejection);
  CHECK(empty.rejection->reason == RejectReason::wrong_length);
  CHECK(empty.rejection->detail == "empty report");
  const DecodedReport bad = d.decode(std::vector<uint8_t>(64, 5));
  REQUIRE(bad.rejection);
  CHECK(bad.rejection->detail == "report id 5 is not a sensor report (1: DK1, 11: DK2/CV1)");
  REQUIRE(d.decode(hand_built_dk1()).ok());
  CHECK(d.protocol() == SensorProtocol::dk1);
  // Locked to DK1 now: a DK2 report is a wrong id.
  const DecodedReport dk2 = d.decode(hand_built_dk2());
  REQUIRE(dk2.rejection);
  CHECK(dk2.rejection->reason == RejectReason::wrong_report_id);
}

TEST_CASE("keep-alive, sensor config and display info feature reports") {
  CHECK(keep_alive_report(SensorProtocol::dk1) == std::vector<uint8_t>{8, 0, 0, 0x10, 0x27});
  CHECK(keep_alive_report(SensorProtocol::dk2) == std::vector<uint8_t>{0x11, 0, 0, 0x0b, 0x10, 0x27});
  const std::vector<uint8_t> config = {2, 0x05, 0x00, 0x44, 0x00, 0xe8, 0x03};
  const std::optional<SensorConfig> c = parse_sensor_config(config);
  REQUIRE(c);
  CHECK(c->command_id == 5);
  CHECK(c->flags == 0x44);
  CHECK(c->interval == 1000);
  CHECK(encode_sensor_config(*c) == config);
  CHECK_FALSE(parse_sensor_config(std::vector<uint8_t>{2, 0, 0}));
  // DK1 display info: 1280x800, 149.76 x 93.6 mm, centre 46.8 mm, lenses 63.5 mm apart, eyes 41 mm away.
  std::vector<uint8_t> info(56, 0);
  info[0] = 9;
  info[3] = 2;
  info[4] = 0x00, info[5] = 0x05;  // 1280
  info[6] = 0x20, info[7] = 0x03;  // 800
  const auto put32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) info[at + size_t(i)] = uint8_t(v >> (8 * i));
  };
  put32(8, 149760), put32(12, 93600), put32(16, 46800), put32(20, 63500), put32(24, 41000), put32(28, 41000);
  put32(32, 0x3f800000);  // 1.0f
  put32(36, 0x3e800000);  // 0.25f
  const std::optional<DisplayInfo> d = parse_display_info(info);
  REQUIRE(d);
  CHECK(d->distortion_type == 2);
  CHECK(d->width_px == 1280);
  CHECK(d->height_px == 800);
  CHECK(d->width_mm == Approx(149.76));
  CHECK(d->height_mm == Approx(93.6));
  CHECK(d->vertical_center_mm == Approx(46.8));
  CHECK(d->lens_separation_mm == Approx(63.5));
  CHECK(d->eye_to_screen_mm[1] == Approx(41.0));
  CHECK(d->distortion[0] == 1.0f);
  CHECK(d->distortion[1] == 0.25f);
  CHECK(display_info_text(*d) == "1280x800 panel, 149.76 x 93.60 mm, lenses 63.50 mm apart");
  CHECK_FALSE(parse_display_info(std::span(info).first(40)));
}
