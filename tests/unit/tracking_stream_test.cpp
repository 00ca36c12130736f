// Streaming from a device (docs/tracking.md, streaming): keep-alives on time, a bounded queue that never blocks the
// reader, a clean end when the device goes away and a device that opens again; over the recorded-report device and
// over hidapi with its C functions scripted (fake_hidapi.cpp).
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "core/diagnostics.hpp"
#include "fake_hidapi.hpp"
#include "tracking/enumeration.hpp"
#include "tracking/hidapi_device.hpp"
#include "tracking/live_pose_source.hpp"
#include "tracking/recorded_device.hpp"
#include "tracking/sensor_stream.hpp"
#include "tracking_synthetic.hpp"

using namespace vrg::tracking;
namespace fake_hid = vrg::test::fake_hid;

namespace {

// A still head for duration_s, as DK2 (2 samples every 2 ms) or DK1 (3 every 3 ms) reports.
Recording still_recording(double duration_s, SensorProtocol protocol = SensorProtocol::dk2) {
  const vrg::test::Motion motion(glm::dquat(1, 0, 0, 0), {vrg::test::MotionSegment::still(duration_s)});
  vrg::test::RecordingPlan plan;
  plan.protocol = protocol;
  plan.samples_per_report = protocol == SensorProtocol::dk1 ? 3 : 2;
  Recording rec = vrg::test::make_recording(vrg::test::synthesize(motion, vrg::test::ImuModel::noise_free()), plan);
  rec.path = "still";
  return rec;
}

// Polls until done() or 20 s of real time; returns done().
template <typename Done>
bool wait_for(Done done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return done();
}

std::vector<double> keep_alive_times(const std::vector<SentReport>& sent, const std::vector<uint8_t>& expected) {
  std::vector<double> out;
  for (const SentReport& s : sent) {
    REQUIRE(s.bytes == expected);
    out.push_back(s.time_s);
  }
  return out;
}

struct StreamFixture {
  ManualClock clock{100.0};
  RecordedDevice* device = nullptr;
  std::unique_ptr<SensorStream> stream;

  StreamFixture(Recording rec, RecordedDeviceOptions options, StreamOptions stream_options = {},
                std::optional<SensorProtocol> protocol = SensorProtocol::dk2) {
    auto d = std::make_unique<RecordedDevice>(std::move(rec), clock, std::move(options));
    device = d.get();
    stream = std::make_unique<SensorStream>(std::move(d), protocol, clock, stream_options);
  }
};

fake_hid::Device fake_dk2(const std::string& path) {
  fake_hid::Device d;
  d.path = path;
  d.vendor_id = 0x2833;
  d.product_id = 0x0021;
  d.product = "Rift DK2";
  return d;
}

std::vector<fake_hid::Read> report_reads(const Recording& rec, size_t count) {
  std::vector<fake_hid::Read> out;
  for (size_t i = 0; i < count && i < rec.reports.size(); ++i) out.push_back(fake_hid::Read::report(rec.reports[i].bytes));
  return out;
}

}  // namespace

TEST_CASE("keep-alives are sent before their interval runs out while reports stream") {
  for (SensorProtocol protocol : {SensorProtocol::dk2, SensorProtocol::dk1}) {
    StreamFixture f(still_recording(35.0, protocol), {}, {}, protocol);
    REQUIRE(wait_for([&] { return f.stream->ended(); }));
    const std::vector<double> t = keep_alive_times(f.device->sent(), keep_alive_report(protocol));
    // Sent at open, then whenever less than 0.2 s of the 10 s interval is left: 0, 9.8, 19.6 and 29.4 s.
    REQUIRE(t.size() == 4);
    CHECK(t[0] == 0.0);
    for (size_t i = 1; i < t.size(); ++i) {
      CHECK(t[i] - t[i - 1] >= 9.8);
      CHECK(t[i] - t[i - 1] < 9.8 + 0.004);  // the next report after it fell due
    }
    CHECK(f.stream->stats().keep_alives_sent == 4);
  }
}

TEST_CASE("a silent device still gets its keep-alives on time") {
  RecordedDeviceOptions options;
  options.disconnect_at_end = false;
  Recording one = still_recording(0.001);
  one.reports.resize(1);
  StreamFixture f(one, options);  // after its one report it says nothing: every read times out
  REQUIRE(wait_for([&] { return f.device->sent().size() >= 5; }));
  const std::vector<SentReport> sent = f.device->sent();
  for (size_t i = 1; i < 5; ++i) {
    CHECK(sent[i].time_s - sent[i - 1].time_s >= 9.8);
    CHECK(sent[i].time_s - sent[i - 1].time_s <= 9.8 + 0.001);  // reads wake for it
  }
}

TEST_CASE("a slow consumer loses the oldest samples and the reader never blocks") {
  const Recording rec = still_recording(40.0);
  const size_t total = rec.reports.size();
  StreamOptions options;
  options.queue_reports = 64;
  StreamFixture f(rec, {}, options);
  // Nobody drains until the reader has read all 20,000 reports: a reader that waited for room would never end.
  REQUIRE(wait_for([&] { return f.stream->ended(); }));
  std::vector<RawReport> got;
  CHECK(f.stream->drain(got) == 64);
  const StreamStats s = f.stream->stats();
  CHECK(s.reports_read == total);
  CHECK(s.dropped.reports == total - 64);
  CHECK(s.dropped.samples == 2 * (total - 64));
  // What is left are the newest reports, in order.
  REQUIRE(got.size() == 64);
  for (size_t i = 0; i < 64; ++i) {
    const std::vector<uint8_t>& expected = rec.reports[total - 64 + i].bytes;
    CHECK(std::equal(expected.begin(), expected.end(), got[i].view().begin(), got[i].view().end()));
  }
  CHECK(got.back().host_time_s == Approx(100.0 + rec.time_s(total - 1)));
}

TEST_CASE("an unplug mid-stream ends the stream cleanly with a message") {
  RecordedDeviceOptions options;
  options.disconnect_after_reports = 500;
  options.info.path = "/dev/hidraw7";
  auto f = std::make_unique<StreamFixture>(still_recording(10.0), options);
  REQUIRE(wait_for([&] { return f->stream->ended(); }));
  CHECK(f->stream->end_message() ==
        "the device at /dev/hidraw7 stopped responding (No such device); it was probably unplugged: plug it in and "
        "open it again");
  LivePoseSource source(std::move(f->stream), SensorProtocol::dk2, SourceInfo{"test"}, PoseSourceOptions{});
  REQUIRE(source.pose_at(1e9));
  const PoseStats s = source.stats();
  CHECK(s.ended);
  CHECK(s.samples == 1000);
  CHECK(s.end_message.find("/dev/hidraw7") != std::string::npos);
}

TEST_CASE("a reader that fails ends the stream with the reason") {
  RecordedDeviceOptions options;
  options.info.path = "/dev/hidraw8";
  options.throw_on_read = "injected failure";
  StreamFixture f(still_recording(0.1), options);
  REQUIRE(wait_for([&] { return f.stream->ended(); }));
  CHECK(f.stream->end_message() == "the reader of /dev/hidraw8 failed: injected failure");
}

TEST_CASE("the config and display info are read at open and raw sensor axes are switched to the head frame") {
  RecordedDeviceOptions options;
  options.feature_reports[kFeatureSensorConfig] = {2, 0, 0, kConfigSensorCoordinates, 1, 0xe8, 0x03};
  std::vector<uint8_t> info(56, 0);
  info[0] = kFeatureDisplayInfo;
  info[4] = 0x80, info[5] = 0x07;  // 1920
  info[6] = 0x38, info[7] = 0x04;  // 1080
  options.feature_reports[kFeatureDisplayInfo] = info;
  StreamFixture f(still_recording(0.1), options);
  REQUIRE(wait_for([&] { return f.stream->ended(); }));
  const DeviceFeatures& d = f.stream->features();
  REQUIRE(d.display);
  CHECK(d.display->width_px == 1920);
  CHECK(d.display->height_px == 1080);
  REQUIRE(d.config);
  CHECK(d.switched_to_head_frame);
  const std::vector<SentReport> sent = f.device->sent();
  REQUIRE(sent.size() >= 2);
  // The config went back first, with the head frame and calibration on, then the first keep-alive.
  CHECK(sent[0].bytes == std::vector<uint8_t>{2, 0, 0, kConfigUseCalibration | kConfigAutoCalibration, 1, 0xe8, 0x03});
  CHECK(sent[1].bytes == keep_alive_report(SensorProtocol::dk2));
}

TEST_CASE("a keep-alive the device refuses is counted and tried again") {
  RecordedDeviceOptions options;
  options.fail_sends = true;
  StreamFixture f(still_recording(1.0), options);
  REQUIRE(wait_for([&] { return f.stream->ended(); }));
  const StreamStats s = f.stream->stats();
  CHECK(s.keep_alives_sent == 0);
  CHECK(s.keep_alive_failures >= 10);  // every 0.1 s over the second
  CHECK(s.keep_alive_failures <= 12);
}

TEST_CASE("a device of unknown ids gets the keep-alive of the protocol its first report shows") {
  StreamFixture f(still_recording(1.0, SensorProtocol::dk1), {}, {}, std::nullopt);
  REQUIRE(wait_for([&] { return f.stream->ended(); }));
  const std::vector<SentReport> sent = f.device->sent();
  REQUIRE(sent.size() == 1);
  CHECK(sent[0].bytes == keep_alive_report(SensorProtocol::dk1));
  CHECK(sent[0].time_s == 0.0);  // when the first report came
}

TEST_CASE("over hidapi a headset streams, ends when unplugged and opens again") {
  fake_hid::reset();
  const Recording rec = still_recording(1.0);
  fake_hid::add_device(fake_dk2("/dev/hidraw3"));
  std::vector<fake_hid::Read> reads = report_reads(rec, 100);
  reads.insert(reads.begin() + 50, fake_hid::Read::timeout());
  reads.push_back(fake_hid::Read::error());
  fake_hid::push_reads("/dev/hidraw3", reads);
  {
    std::unique_ptr<PoseSource> source = open_pose_source("auto", {}, hidapi_backend(), steady_clock());
    CHECK(source->info().description == "Rift DK2 2833:0021 at /dev/hidraw3");
    CHECK(fake_hid::open_handles("/dev/hidraw3") == 1);
    REQUIRE(wait_for([&] {
      source->pose_at(steady_now_s());
      return source->stats().ended;
    }));
    const PoseStats s = source->stats();
    CHECK(s.samples == 200);
    CHECK(s.end_message.find("/dev/hidraw3 stopped responding (No such device)") != std::string::npos);
    const std::vector<std::vector<uint8_t>> sent = fake_hid::sent_feature_reports("/dev/hidraw3");
    REQUIRE_FALSE(sent.empty());
    CHECK(sent.front() == keep_alive_report(SensorProtocol::dk2));
  }
  CHECK(fake_hid::open_handles("/dev/hidraw3") == 0);  // closed with the source
  // Plugged in again: the same spec opens it and it streams.
  fake_hid::unplug("/dev/hidraw3");
  fake_hid::add_device(fake_dk2("/dev/hidraw3"));
  fake_hid::push_reads("/dev/hidraw3", report_reads(rec, 30));
  std::unique_ptr<PoseSource> again = open_pose_source("2833:0021", {}, hidapi_backend(), steady_clock());
  REQUIRE(wait_for([&] {
    again->pose_at(steady_now_s());
    return again->stats().samples == 60;
  }));
  CHECK_FALSE(again->stats().ended);
  fake_hid::unplug("/dev/hidraw3");  // reads fail from now on
  REQUIRE(wait_for([&] {
    again->pose_at(steady_now_s());
    return again->stats().ended;
  }));
}

TEST_CASE("probing lists each known headset interface and whether it opens") {
  fake_hid::reset();
  fake_hid::Device cv1 = fake_dk2("/dev/hidraw1");
  cv1.product_id = 0x0031;
  fake_hid::Device cv1_radio = cv1;
  cv1_radio.path = "/dev/hidraw2";
  cv1_radio.interface_number = 1;
  fake_hid::Device locked = fake_dk2("/dev/hidraw4");
  locked.open_error = "Permission denied";
  fake_hid::Device keyboard{"/dev/hidraw0", 0x046d, 0xc52b, 2, "USB Receiver"};
  for (const fake_hid::Device& d : {cv1, cv1_radio, locked, keyboard}) fake_hid::add_device(d);
  const std::vector<ProbedDevice> found = probe_headsets(hidapi_backend());
  REQUIRE(found.size() == 2);
  CHECK(found[0].info.path == "/dev/hidraw1");
  CHECK(found[0].model == RiftModel::cv1);
  CHECK(found[0].opens);
  CHECK(found[1].info.path == "/dev/hidraw4");
  CHECK_FALSE(found[1].opens);
  CHECK(found[1].open_error == "Permission denied");
  CHECK(fake_hid::open_handles("/dev/hidraw1") == 0);
}

TEST_CASE("a headset that cannot be opened or is not there is a runtime failure that says how to grant access") {
  // The message of the runtime failure opening spec gives.
  const auto failure = [](const std::string& spec) -> std::string {
    try {
      open_pose_source(spec, {}, hidapi_backend(), steady_clock());
    } catch (const vrg::RuntimeFailure& e) {
      return e.what();
    }
    FAIL("opened " << spec);
    return "";
  };
  fake_hid::reset();
  fake_hid::Device locked = fake_dk2("/dev/hidraw4");
  locked.open_error = "Permission denied";
  fake_hid::add_device(locked);
  fake_hid::add_device({"/dev/hidraw0", 0x046d, 0xc52b, 2, "USB Receiver"});
  const std::string denied = failure("auto");
  CHECK(denied.find("cannot open Rift DK2 2833:0021 at /dev/hidraw4: Permission denied\n") == 0);
  CHECK(denied.find("70-vrgraph-hmd.rules") != std::string::npos);
  CHECK(failure("1234:5678").find("no HID device 1234:5678 found\nHID devices seen (2):\n  /dev/hidraw0 046d:c52b "
                                  "interface 2 \"USB Receiver\"\n  /dev/hidraw4 2833:0021 interface 0 \"Rift DK2\"\n") == 0);
  CHECK(failure("/dev/hidraw9").find("cannot open the HID device at /dev/hidraw9: No such file or directory") == 0);
  fake_hid::Device silent = fake_dk2("/dev/hidraw6");
  silent.open_error = fake_hid::kFailWithoutReason;
  fake_hid::reset();
  fake_hid::add_device(silent);
  CHECK(failure("auto").find("cannot open Rift DK2 2833:0021 at /dev/hidraw6: unknown hidapi error\n") == 0);
  fake_hid::reset();
  const std::string none = failure("auto");
  CHECK(none.find("no headset found (looked for Rift DK1 2833:0001, Rift DK2 2833:0021, Rift DK2 2833:2021, Rift CV1 "
                  "2833:0031 interface 0)\n") == 0);
  if (hidraw_nodes().empty()) CHECK(none.find("HID devices seen: none, and there are no /dev/hidraw* nodes") != std::string::npos);
}

TEST_CASE("hidraw nodes the enumeration missed are listed too") {
  const std::string m = no_headset_message({{"/dev/hidraw0", 0x046d, 0xc52b, -1, ""}}, {"/dev/hidraw0", "/dev/hidraw1"});
  CHECK(m.find("HID devices seen (2):\n  /dev/hidraw0 046d:c52b\n  /dev/hidraw1 (not enumerated)\n") != std::string::npos);
}
