// Recordings (docs/tracking.md, recording format and replay): the text format both ways, every error a
// malformed file gets, atomic writing, and the recordings shipped in configs/tracking.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "../support/temp_dir.hpp"
#include "core/diagnostics.hpp"
#include "tracking/recording.hpp"
#include "tracking/replay_pose_source.hpp"
#include "tracking_synthetic.hpp"

using namespace vrg::tracking;
using vrg::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::string src(const std::string& rel) { return std::string(VRGRAPH_SOURCE_DIR) + "/" + rel; }

// Every diagnostic of a malformed recording, formatted.
std::string errors_of(const std::string& text) {
  try {
    parse_recording(text, "r.txt");
  } catch (const vrg::InputError& e) {
    return e.diagnostics().format();
  }
  return "";
}

const std::string kHeader = "# vrgraph-hid 1 vid=2833 pid=0021\n";

}  // namespace

TEST_CASE("a recording reads back what was written, byte for byte") {
  Recording rec;
  rec.vendor_id = 0x2833;
  rec.product_id = 0x2021;
  rec.comments = {"a comment", "another"};
  rec.reports.push_back({1000, {0x0b, 0x00, 0xff, 0x7a}, 0});
  rec.reports.push_back({1000, {0x01}, 0});
  rec.reports.push_back({2500, std::vector<uint8_t>(64, 0xab), 0});
  const std::string text = format_recording(rec);
  CHECK(text.rfind("# vrgraph-hid 1 vid=2833 pid=2021\n# a comment\n# another\n1000 0b00ff7a\n1000 01\n2500 abab", 0) == 0);
  const Recording back = parse_recording(text, "mem");
  CHECK(back.vendor_id == 0x2833);
  CHECK(back.product_id == 0x2021);
  CHECK(back.comments == rec.comments);
  REQUIRE(back.reports.size() == 3);
  CHECK(back.reports[0].bytes == rec.reports[0].bytes);
  CHECK(back.reports[2].bytes == rec.reports[2].bytes);
  CHECK(back.reports[2].line == 6);
  CHECK(back.time_s(2) == Approx(0.0015));
  CHECK(back.duration_s() == Approx(0.0015));
  CHECK(format_recording(back) == text);
  // Upper-case hex, CRLF line ends, tabs and blank lines are read too.
  const Recording loose = parse_recording("# vrgraph-hid 1 vid=2833 pid=21\r\n\r\n7\t0B0C\r\n", "mem");
  CHECK(loose.product_id == 0x21);
  CHECK(loose.reports[0].bytes == std::vector<uint8_t>{0x0b, 0x0c});
  // A line of only spaces and tabs is blank too, not a comment.
  const Recording spaced = parse_recording("# vrgraph-hid 1 vid=2833 pid=21\n  \t\n7 0b0c\n \n", "mem");
  CHECK(spaced.reports.size() == 1);
  CHECK(spaced.comments.empty());
}

TEST_CASE("every problem of a malformed recording is reported at its line and column") {
  CHECK(errors_of("") == "r.txt: error: empty file: expected the header '# vrgraph-hid 1 vid=VVVV pid=PPPP'\n");
  CHECK(errors_of("100 0b00\n") ==
        "r.txt:1:1: error: expected the header '# vrgraph-hid 1 vid=VVVV pid=PPPP' on the first line\n");
  CHECK(errors_of("# vrgraph-hid 1 vid=2833\n1 00\n") ==
        "r.txt:1:1: error: the header must read '# vrgraph-hid 1 vid=VVVV pid=PPPP'\n");
  CHECK(errors_of("# vrgraph-hid 2 vid=2833 pid=0021\n1 00\n") ==
        "r.txt:1:15: error: unsupported recording version '2' (this build reads version 1)\n");
  CHECK(errors_of("# vrgraph-hid 1 vid=28g3 pid=00211\n1 00\n") ==
        "r.txt:1:17: error: bad 'vid=28g3': expected vid= and 1 to 4 hex digits\n"
        "r.txt:1:26: error: bad 'pid=00211': expected pid= and 1 to 4 hex digits\n");
  CHECK(errors_of(kHeader) == "r.txt: error: no reports after the header\n");
  // Five broken lines, five errors, in file order.
  CHECK(errors_of(kHeader + "100\n"                  // 2
                            "x1 0b00\n"              // 3
                            "200 0b0\n"              // 4
                            "300 0b0g\n"             // 5
                            "400 0b00 extra\n"       // 6
                            "500 0b00\n"             // 7: fine
                            "450 0b00\n") ==         // 8: earlier than 500
        "r.txt:2:1: error: expected 'HOST_TIME_US HEX_BYTES', found 1 fields\n"
        "r.txt:3:1: error: bad time 'x1': expected microseconds, a whole number\n"
        "r.txt:4:5: error: odd number of hex digits (3) in the report bytes\n"
        "r.txt:5:8: error: bad hex digit 'g' in the report bytes\n"
        "r.txt:6:1: error: expected 'HOST_TIME_US HEX_BYTES', found 3 fields\n"
        "r.txt:8:1: error: time 450 us is earlier than the previous report's 500 us\n");
  // A replay steps through the whole span, so one of more than a day is refused; a day exactly is read.
  CHECK(errors_of(kHeader + "0 00\n86400000001 00\n") ==
        "r.txt:3:1: error: time 86400000001 us is more than a day after the first report's 0 us: a recording spans a "
        "day at most\n");
  CHECK(errors_of(kHeader + "0 00\n86400000000 00\n").empty());
  CHECK(errors_of(kHeader + "-5 00\n") == "r.txt:2:1: error: bad time '-5': expected microseconds, a whole number\n");
  CHECK(errors_of(kHeader + "1 " + std::string(514, 'a') + "\n") ==
        "r.txt:2:3: error: a report of 257 bytes: more than the 256 a report can hold\n");
  // A file with very many errors is not reported line by line to its end.
  std::string many = kHeader;
  for (int i = 0; i < 100; ++i) many += "bad\n";
  const std::string e = errors_of(many);
  CHECK(std::count(e.begin(), e.end(), '\n') == 21);
  CHECK(e.find("r.txt:22: note: too many errors; the rest of the file is not checked") != std::string::npos);
}

TEST_CASE("a recording that cannot be read is an input error naming the file") {
  try {
    read_recording("/nonexistent/rec.txt");
    FAIL("read");
  } catch (const vrg::InputError& e) {
    CHECK(std::string(e.what()) == "cannot read recording '/nonexistent/rec.txt': No such file or directory");
  }
}

TEST_CASE("a recording is written atomically") {
  TempDir dir;
  Recording rec;
  rec.vendor_id = 0x2833;
  rec.product_id = 0x0001;
  rec.reports.push_back({5, {1, 2, 3}, 0});
  const std::string path = dir.file("r.txt");
  write_recording(path, rec);
  CHECK(read_recording(path).reports[0].bytes == std::vector<uint8_t>{1, 2, 3});
  // A folder that is not there: the failure names the file and nothing is left behind.
  const std::string missing = (dir.path / "no" / "r.txt").string();
  CHECK_THROWS_WITH(write_recording(missing, rec), Catch::Contains(missing));
  CHECK_FALSE(fs::exists(dir.path / "no"));
  CHECK(dir.entries() == 1);
}

TEST_CASE("the shipped recordings are labelled synthetic and replay to their motion") {
  for (const vrg::test::ShippedRecording& shipped : vrg::test::shipped_recordings()) {
    INFO(shipped.file);
    const Recording rec = read_recording(src("configs/tracking/" + shipped.file));
    REQUIRE_FALSE(rec.comments.empty());
    CHECK(rec.comments[0].rfind("synthetic: not recorded from a headset", 0) == 0);
    double worst_deg = 0;
    uint64_t samples = 0;
    PoseSourceOptions options;
    options.on_sample = [&](const TrackedPose& p) {
      const double t = double(p.sample_index - 1) * 1e-3;  // no sample is lost: the n-th is at (n - 1) ms
      worst_deg = std::max(worst_deg, vrg::test::orientation_error(p.orientation, shipped.motion.orientation(t)).total_deg);
      ++samples;
    };
    ReplayPoseSource replay(rec, options);
    REQUIRE(replay.pose_at(rec.duration_s()));
    CHECK(samples == uint64_t(std::llround(shipped.motion.duration_s() * 1e3)) + 1);
    CHECK(replay.stats().rejected() == 0);
    CAPTURE(worst_deg);
    CHECK(worst_deg < 1.0);
  }
}

TEST_CASE("replaying one file twice gives bit-identical poses") {
  const std::string path = src("configs/tracking/rift_dk2_synthetic.txt");
  ReplayPoseSource a(read_recording(path), {}), b(read_recording(path), {});
  std::vector<TrackedPose> first;
  for (int frame = 0; frame < 600; ++frame) {
    const double t = frame / 90.0;
    const std::optional<TrackedPose> pa = a.pose_at(t), pb = b.pose_at(t);
    REQUIRE(pa.has_value() == pb.has_value());
    if (!pa) continue;
    CHECK(std::memcmp(&*pa, &*pb, sizeof(TrackedPose)) == 0);
    first.push_back(*pa);
  }
  // Going back restarts the replay, with the same answers.
  size_t i = 0;
  for (int frame = 0; frame < 600; ++frame) {
    const std::optional<TrackedPose> p = a.pose_at(frame / 90.0);
    if (p) CHECK(std::memcmp(&*p, &first[i++], sizeof(TrackedPose)) == 0);
  }
  CHECK(i == first.size());
}

// Writes configs/tracking/*.txt again: vrg_tracking_tests "[.generate-recordings]"
TEST_CASE("generate the shipped recordings", "[.generate-recordings]") {
  for (const vrg::test::ShippedRecording& shipped : vrg::test::shipped_recordings())
    write_recording(src("configs/tracking/" + shipped.file), vrg::test::make_shipped_recording(shipped));
}

TEST_CASE("a recording path that names a device or a folder is refused, not read forever") {
  for (const std::string& path : {std::string("/dev/zero"), std::string("/tmp")}) {
    try {
      read_recording(path);
      FAIL("read " << path);
    } catch (const vrg::InputError& e) {
      const std::string why = path == "/tmp" ? "it is a folder, not a file" : "it is not a regular file";
      CHECK(std::string(e.what()).find("cannot read recording '" + path + "': " + why) == 0);
    }
  }
}
