// vrgraph track end to end (docs/tracking.md): listing without a headset, replaying the shipped recordings, poses,
// re-recording, and the exit statuses of bad input and of a missing device.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace vrg::test;

namespace {

const std::string kDk2 = "configs/tracking/rift_dk2_synthetic.txt";

bool has_hidraw_nodes() {
  for (const auto& e : fs::directory_iterator("/dev"))
    if (e.path().filename().string().rfind("hidraw", 0) == 0) return true;
  return false;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The yaw printed on the live line for time t (" t   2.50 s ... yaw   89.93 ...").
double yaw_on_line(const std::string& out, const std::string& t) {
  for (const std::string& l : lines_of(out))
    if (l.rfind("t " + t + " s", 0) == 0) return std::stod(l.substr(l.find("yaw") + 3));
  FAIL("no line for t " << t);
  return 0;
}

}  // namespace

TEST_CASE("track --list on a machine without a headset says so and exits 0") {
  const Result r = vrgraph("track --list");
  INFO(r.out);
  CHECK(r.status == 0);
  CHECK(r.out.find("no headset found (looked for Rift DK1 2833:0001") != std::string::npos);
  CHECK(r.out.find("configs/udev/70-vrgraph-hmd.rules") != std::string::npos);
  if (!has_hidraw_nodes()) CHECK(r.out.find("there are no /dev/hidraw* nodes") != std::string::npos);
  const Result j = vrgraph("track --list --json");
  REQUIRE(j.status == 0);
  const auto doc = nlohmann::json::parse(j.out);
  CHECK(doc["headsets"].empty());
}

TEST_CASE("track without a headset is a runtime failure naming what was looked for") {
  const Result r = vrgraph("track --seconds 0.2");
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(r.out.find("vrgraph: error: no headset found") != std::string::npos);
  CHECK(r.out.find("sudo udevadm control --reload-rules") != std::string::npos);
}

TEST_CASE("track --replay prints a line per 100 ms and a summary, turning with the recorded motion") {
  const Result r = vrgraph("track --replay " + src(kDk2));
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 60 + 6);
  // Still 1 s, then left at 60°/s for 1.5 s: 90° at 2.5 s; back to 0 after the right turn.
  CHECK(yaw_on_line(r.out, "  1.00") == Approx(0).margin(1.0));
  CHECK(yaw_on_line(r.out, "  2.50") == Approx(90).margin(1.5));
  CHECK(yaw_on_line(r.out, "  6.00") == Approx(0).margin(1.5));
  CHECK(r.out.find("samples:  6001 in 6.00 s (1000 Hz), from 3001 reports") != std::string::npos);
  CHECK(r.out.find("rejected: 0\n") != std::string::npos);
  const Result dk1 = vrgraph("track --replay " + src("configs/tracking/rift_dk1_synthetic.txt"));
  INFO(dk1.out);
  CHECK(dk1.status == 0);
  CHECK(dk1.out.find("samples:  2001 in 2.00 s") != std::string::npos);
  CHECK(yaw_on_line(dk1.out, "  2.00") == Approx(45).margin(1.5));
}

TEST_CASE("track --replay --json summarises the replay") {
  const Result r = vrgraph("track --replay " + src(kDk2) + " --json");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["samples"] == 6001);
  CHECK(j["reports"] == 3001);
  CHECK(j["model"] == "Rift DK2");
  CHECK(j["product_id"] == "0021");
  CHECK(j["rejected"]["total"] == 0);
  CHECK(j["rate_hz"].get<double>() == Approx(1000).epsilon(0.01));
  // The recording's gyroscope bias was (1.5, -2.5, 1.0) °/s.
  CHECK(j["gyro_bias_deg_s"][0].get<double>() == Approx(1.5).margin(0.1));
  CHECK(j["gyro_bias_deg_s"][1].get<double>() == Approx(-2.5).margin(0.1));
  CHECK(j["gyro_bias_deg_s"][2].get<double>() == Approx(1.0).margin(0.1));
  CHECK(std::abs(j["final"]["yaw_deg"].get<double>()) < 1.5);
}

TEST_CASE("track --poses writes every sample's orientation, predicted with --predict") {
  const fs::path dir = temp_dir("track_poses");
  const Result r = vrgraph("track --replay " + src(kDk2) + " --poses " + (dir / "p.csv").string() + " --predict 20");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const std::vector<std::string> rows = lines_of(read_file(dir / "p.csv"));
  REQUIRE(rows.size() == 6002);
  CHECK(rows[0] == "t_s,qw,qx,qy,qz");
  CHECK(rows[1].rfind("0.020000,", 0) == 0);  // the first sample, 20 ms ahead
  // The sample at 2.48 s predicted to 2.5 s: a 90° yaw to the left, q = (cos 45°, 0, sin 45°, 0).
  double t, w, x, y, z;
  REQUIRE(std::sscanf(rows[2481].c_str(), "%lf,%lf,%lf,%lf,%lf", &t, &w, &x, &y, &z) == 5);
  CHECK(t == Approx(2.5));
  const double angle_deg = 2 * std::acos(std::min(1.0, std::abs(w * std::cos(M_PI / 4) + y * std::sin(M_PI / 4)))) * 180 / M_PI;
  CHECK(angle_deg < 1.5);
}

TEST_CASE("track --replay --record re-writes the reports it replays") {
  const fs::path dir = temp_dir("track_record");
  const Result r = vrgraph("track --replay " + src(kDk2) + " --seconds 1 --record " + (dir / "cut.txt").string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  const std::vector<std::string> in = lines_of(read_file(src(kDk2))), out = lines_of(read_file(dir / "cut.txt"));
  CHECK(out[0] == "# vrgraph-hid 1 vid=2833 pid=0021");
  CHECK(out[1].rfind("# recorded by vrgraph track from replay of ", 0) == 0);
  // The reports of the first second (the input's first 5 lines are its header and comments), the same bytes,
  // times from 0.
  const long long t0 = std::stoll(in[5]);
  size_t first_second = 0;
  while (std::stoll(in[5 + first_second]) - t0 <= 1000000) ++first_second;
  REQUIRE(out.size() == 2 + first_second);
  CHECK(out[2].rfind("0 ", 0) == 0);
  for (size_t i = 0; i < first_second; ++i) {
    CHECK(out[2 + i].substr(out[2 + i].find(' ')) == in[5 + i].substr(in[5 + i].find(' ')));
    CHECK(std::stoll(out[2 + i]) == std::stoll(in[5 + i]) - t0);
  }
  const Result bad = vrgraph("track --replay " + src(kDk2) + " --seconds 1 --record /proc/vrgraph_cut.txt");
  CHECK(bad.status == 1);
  CHECK(bad.out.find("cannot write '/proc/vrgraph_cut.txt'") != std::string::npos);
  CHECK_FALSE(fs::exists("/proc/vrgraph_cut.txt"));
  const Result poses = vrgraph("track --replay " + src(kDk2) + " --seconds 1 --poses " + (dir / "no" / "p.csv").string());
  CHECK(poses.status == 1);
  CHECK_FALSE(fs::exists(dir / "no"));
}

TEST_CASE("track --replay of a malformed recording exits 2 naming the line") {
  const fs::path dir = temp_dir("track_bad");
  write_text(dir / "bad.txt", "# vrgraph-hid 1 vid=2833 pid=0021\n100 0b00\n200 0b0z\n");
  const Result r = vrgraph("track --replay " + (dir / "bad.txt").string());
  INFO(r.out);
  CHECK(r.status == 2);
  CHECK(r.out.find((dir / "bad.txt").string() + ":3:8: error: bad hex digit 'z' in the report bytes") != std::string::npos);
  const Result missing = vrgraph("track --replay " + (dir / "none.txt").string());
  CHECK(missing.status == 2);
  CHECK(missing.out.find("cannot read recording") != std::string::npos);
}

TEST_CASE("track rejects bad usage with exit 2") {
  for (const std::string& args : {std::string("track --predict 80 --replay ") + src(kDk2),
                                  std::string("track --list --replay ") + src(kDk2), std::string("track --seconds 0"),
                                  std::string("track --replay ") + src(kDk2) + " --tracker auto"}) {
    INFO(args);
    const Result r = vrgraph(args);
    INFO(r.out);
    CHECK(r.status == 2);
  }
  // NaN passes a plain range check (both comparisons fail), and an empty path would read as the option left out:
  // an empty --replay used to open a live device instead.
  for (const auto& [args, said] : {std::pair{std::string("track --predict nan --replay ") + src(kDk2), std::string("--predict: must be a number from 0 to 50, got nan")},
                                   std::pair{std::string("track --seconds nan --replay ") + src(kDk2), std::string("--seconds: must be a number from 0.001 to 86400, got nan")},
                                   std::pair{std::string("track --replay ''"), std::string("--replay: an empty value")},
                                   std::pair{std::string("track --record r.txt --seconds 3601"), std::string("a recording holds up to 3600 s")},
                                   std::pair{std::string("track --replay ") + src(kDk2) + " --poses ''", std::string("--poses: an empty value")}}) {
    INFO(args);
    const Result r = vrgraph(args);
    INFO(r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find(said) != std::string::npos);
  }
  const Result spec = vrgraph("track --tracker bogus");
  CHECK(spec.status == 2);
  CHECK(spec.out.find("tracker 'bogus': expected auto, replay:FILE, VID:PID") != std::string::npos);
}
