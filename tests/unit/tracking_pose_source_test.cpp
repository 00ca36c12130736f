// Pose sources (docs/tracking.md, pose sources): what a tracker spec names, the deterministic replay's clock and
// prediction, the paced replay, and a live stream giving what the replay of its reports gives.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "core/diagnostics.hpp"
#include "tracking/live_pose_source.hpp"
#include "tracking/recorded_device.hpp"
#include "tracking/replay_pose_source.hpp"
#include "tracking/tracker_spec.hpp"
#include "tracking_synthetic.hpp"

using namespace vrg::tracking;

namespace {

std::string src(const std::string& rel) { return std::string(VRGRAPH_SOURCE_DIR) + "/" + rel; }

const vrg::test::ShippedRecording& shipped_dk2() {
  static const std::vector<vrg::test::ShippedRecording> all = vrg::test::shipped_recordings();
  return all.front();
}

// The recording of the DK2 motion, made in memory.
Recording dk2_recording() {
  Recording rec = vrg::test::make_shipped_recording(shipped_dk2());
  rec.path = "dk2";
  return rec;
}

// A backend with nothing in it: replay specs never ask it.
class NoDevices : public HidBackend {
 public:
  std::vector<HidDeviceInfo> enumerate(uint16_t, uint16_t) override { return {}; }
  std::unique_ptr<HidDevice> open(const HidDeviceInfo&, std::string& error) override {
    error = "none";
    return nullptr;
  }
};

}  // namespace

TEST_CASE("a tracker spec names auto, a replay, ids or a hidraw path") {
  CHECK(parse_tracker_spec("auto").kind == TrackerSpec::Kind::automatic);
  const TrackerSpec replay = parse_tracker_spec("replay:configs/tracking/x.txt");
  CHECK(replay.kind == TrackerSpec::Kind::replay);
  CHECK(replay.file == "configs/tracking/x.txt");
  const TrackerSpec ids = parse_tracker_spec("2833:21");
  CHECK(ids.kind == TrackerSpec::Kind::ids);
  CHECK(ids.vendor_id == 0x2833);
  CHECK(ids.product_id == 0x0021);
  const TrackerSpec path = parse_tracker_spec("/dev/hidraw2");
  CHECK(path.kind == TrackerSpec::Kind::path);
  CHECK(path.file == "/dev/hidraw2");
  for (const char* bad : {"", "replay:", "2833:", "2833:12345", "x:y", "hidraw0"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_tracker_spec(bad), vrg::InputError);
  }
  CHECK_THROWS_WITH(parse_tracker_spec("atuo"),
                    "tracker 'atuo': expected auto, replay:FILE, VID:PID in hex (such as 2833:0021) or a hidraw path "
                    "(such as /dev/hidraw0) (did you mean 'auto'?)");
}

TEST_CASE("a replay takes in the reports up to t and predicts to t within the horizon") {
  size_t reports_seen = 0;
  PoseSourceOptions options;
  options.on_report = [&](double, std::span<const uint8_t>) { ++reports_seen; };
  const Recording rec = dk2_recording();
  ReplayPoseSource replay(rec, options);
  CHECK(replay.info().model == RiftModel::dk2);
  CHECK(replay.info().duration_s == Approx(rec.duration_s()));
  CHECK_FALSE(replay.pose_at(-0.001));
  CHECK(reports_seen == 0);
  // Reports at or before t, not one more.
  const double t = 2.0;
  const std::optional<TrackedPose> p = replay.pose_at(t);
  REQUIRE(p);
  size_t expected = 0;
  while (expected < rec.reports.size() && rec.time_s(expected) <= t) ++expected;
  CHECK(reports_seen == expected);
  CHECK(p->sample_time_s <= t);
  CHECK(t - p->sample_time_s < 0.004);  // the newest sample is a report or two old
  CHECK(p->predicted_for_s == t);
  // Turning left at 60°/s: the prediction is about that rotation ahead of its sample.
  CHECK(p->angular_velocity_rad_s.y == Approx(60 * std::numbers::pi / 180).epsilon(0.02));
  // Past the end the prediction stops at the horizon.
  const std::optional<TrackedPose> late = replay.pose_at(rec.duration_s() + 1.0);
  REQUIRE(late);
  CHECK(late->predicted_for_s == Approx(late->sample_time_s + 0.05));
  const PoseStats s = replay.stats();
  CHECK(s.ended);
  CHECK(s.samples == 6001);
  CHECK(s.reports == rec.reports.size());
  CHECK(s.rate_hz == Approx(1000).epsilon(0.002));
  CHECK(glm::length(s.gyro_bias_rad_s - shipped_dk2().imu.gyro_bias_rad_s) < 0.003);
}

TEST_CASE("a paced replay runs on the clock it was opened at and knows only the reports up to now") {
  ManualClock clock(500.0);
  PacedReplayPoseSource paced(dk2_recording(), {}, clock);
  ReplayPoseSource plain(dk2_recording(), {});
  // At 500 s only the recording's first report has arrived: a pose of its sample, not of the one 1.25 s in.
  const std::optional<TrackedPose> early = paced.pose_at(501.25);
  REQUIRE(early);
  CHECK(early->sample_time_s < 500.01);
  clock.sleep_until_s(501.25);
  const std::optional<TrackedPose> a = paced.pose_at(501.25), b = plain.pose_at(1.25);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a->orientation == b->orientation);
  CHECK(a->sample_time_s == Approx(b->sample_time_s + 500.0));
  CHECK(a->predicted_for_s == Approx(501.25));
  // A display time ahead of the clock is a prediction from the last report that has arrived.
  const std::optional<TrackedPose> ahead = paced.pose_at(501.27);
  REQUIRE(ahead);
  CHECK(ahead->sample_time_s <= 501.25);
  CHECK(ahead->predicted_for_s == Approx(501.27));
}

TEST_CASE("open_pose_source opens a replay and rejects a bad spec or a malformed recording") {
  NoDevices none;
  ManualClock clock;
  std::unique_ptr<PoseSource> s =
      open_pose_source("replay:" + src("configs/tracking/rift_dk1_synthetic.txt"), {}, none, clock);
  CHECK(s->info().model == RiftModel::dk1);
  REQUIRE(s->pose_at(1.0));
  CHECK(s->stats().rejected() == 0);
  PoseSourceOptions paced;
  paced.pace_replay = true;
  const std::unique_ptr<PoseSource> live_like =
      open_pose_source("replay:" + src("configs/tracking/rift_dk1_synthetic.txt"), paced, none, clock);
  clock.sleep_until_s(clock.now_s() + 0.5);
  CHECK(live_like->pose_at(clock.now_s()));
  CHECK_THROWS_AS(open_pose_source("bogus", {}, none, clock), vrg::InputError);
  CHECK_THROWS_WITH(open_pose_source("replay:/nonexistent.txt", {}, none, clock),
                    Catch::Contains("cannot read recording '/nonexistent.txt'"));
}

TEST_CASE("a live stream of recorded reports gives the poses their replay gives") {
  const Recording rec = dk2_recording();
  ManualClock clock(100.0);
  auto device = std::make_unique<RecordedDevice>(rec, clock);
  auto stream = std::make_unique<SensorStream>(std::move(device), SensorProtocol::dk2, clock);
  LivePoseSource live(std::move(stream), SensorProtocol::dk2, SourceInfo{"live"}, PoseSourceOptions{});
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!live.stats().ended && std::chrono::steady_clock::now() < until) {
    live.pose_at(clock.now_s());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  REQUIRE(live.stats().ended);
  ReplayPoseSource replay(rec, {});
  const std::optional<TrackedPose> a = live.pose_at(1e9), b = replay.pose_at(1e9);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(live.stats().dropped_reports == 0);
  CHECK(a->sample_index == b->sample_index);
  CHECK(a->orientation == b->orientation);  // the same decoder and filter, bit for bit
  CHECK(a->sample_time_s == Approx(b->sample_time_s + 100.0));  // each on its own clock
}
