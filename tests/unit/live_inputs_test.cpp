// The inputs of live frames without a GPU: the head pose and its rotations against closed forms, the built-in
// motions, the pose and gaze path files (every malformed-file class), and the frame source.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "core/diagnostics.hpp"
#include "graph/frame_source.hpp"
#include "optics/head_pose.hpp"
#include "scene/motion.hpp"

using namespace vrg;
using Catch::Matchers::Contains;

namespace {

constexpr double kPi = std::numbers::pi;

// Closed-form rotation matrices (right-handed, column vectors).
glm::dmat3 rot_y(double a) { return {{std::cos(a), 0, -std::sin(a)}, {0, 1, 0}, {std::sin(a), 0, std::cos(a)}}; }
glm::dmat3 rot_x(double a) { return {{1, 0, 0}, {0, std::cos(a), std::sin(a)}, {0, -std::sin(a), std::cos(a)}}; }
glm::dmat3 rot_z(double a) { return {{std::cos(a), std::sin(a), 0}, {-std::sin(a), std::cos(a), 0}, {0, 0, 1}}; }

double max_abs(const glm::dmat3& a, const glm::dmat3& b) {
  double m = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
  return m;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.diagnostics().format() + e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the identity head pose leaves the rest view exactly as it is") {
  const glm::dmat4 rest = glm::lookAt(glm::dvec3(10, 20, 800), glm::dvec3(0, 0, 0), glm::dvec3(0, 1, 0));
  const glm::dmat4 v = optics::head_view(rest, {});
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) CHECK(v[c][r] == rest[c][r]);
}

TEST_CASE("a head turned left by yaw sees a point straight ahead on its right") {
  const optics::HeadPose turned{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(90, 0, 0)};
  const glm::dvec4 p = optics::head_view(glm::dmat4(1.0), turned) * glm::dvec4(0, 0, -1000, 1);
  CHECK(p.x == Approx(1000).margin(1e-9));
  CHECK(p.z == Approx(0).margin(1e-9));
  // A head moved 100 mm to the right sees the point 100 mm to its left.
  const optics::HeadPose moved{{100, 0, 0}, {1, 0, 0, 0}};
  const glm::dvec4 q = optics::head_view(glm::dmat4(1.0), moved) * glm::dvec4(0, 0, -1000, 1);
  CHECK(q.x == Approx(-100));
}

TEST_CASE("yaw pitch roll compose as Ry Rx R-z and decompose back") {
  for (const glm::dvec3 a : {glm::dvec3(30, 10, 5), glm::dvec3(-120, -45, 80), glm::dvec3(179, 89, -179)}) {
    const glm::dquat q = optics::from_yaw_pitch_roll_deg(a.x, a.y, a.z);
    const glm::dmat3 want = rot_y(a.x * kPi / 180) * rot_x(a.y * kPi / 180) * rot_z(-a.z * kPi / 180);
    CHECK(max_abs(glm::mat3_cast(q), want) < 1e-12);
    const glm::dvec3 back = optics::yaw_pitch_roll_deg(q);
    CHECK(back.x == Approx(a.x).margin(1e-9));
    CHECK(back.y == Approx(a.y).margin(1e-9));
    CHECK(back.z == Approx(a.z).margin(1e-9));
  }
}

TEST_CASE("a rotation vector is the exact quaternion of its axis and angle") {
  const glm::dquat q = optics::rotation_vector({0, 0.5, 0});  // 0.5 rad about +Y
  CHECK(max_abs(glm::mat3_cast(q), rot_y(0.5)) < 1e-15);
  CHECK(optics::rotation_vector({0, 0, 0}) == glm::dquat(1, 0, 0, 0));
  CHECK(optics::angle_between_deg(optics::from_yaw_pitch_roll_deg(10, 0, 0), optics::from_yaw_pitch_roll_deg(-25, 0, 0)) ==
        Approx(35));
  const glm::dquat r = optics::from_yaw_pitch_roll_deg(0, 30, 0);
  CHECK(optics::angle_between_deg(r, -r) == Approx(0).margin(1e-6));  // q and -q are one rotation
}

TEST_CASE("head poses interpolate linearly in position and along the shorter arc in orientation") {
  const optics::HeadPose a{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(0, 0, 0)};
  const optics::HeadPose b{{100, -40, 20}, -optics::from_yaw_pitch_roll_deg(90, 0, 0)};  // the same rotation as +q
  const optics::HeadPose m = optics::interpolate(a, b, 0.25);
  CHECK(m.position_mm.x == Approx(25));
  CHECK(m.position_mm.y == Approx(-10));
  CHECK(optics::yaw_pitch_roll_deg(m.orientation).x == Approx(22.5));
}

TEST_CASE("built-in motions follow their closed forms") {
  using scene::motion_pose;
  using scene::parse_motion;
  CHECK(optics::yaw_pitch_roll_deg(motion_pose(parse_motion("yaw:90"), 0.5).orientation).x == Approx(45));
  CHECK(optics::yaw_pitch_roll_deg(motion_pose(parse_motion("pitch:-20"), 1.5).orientation).y == Approx(-30));
  CHECK(optics::yaw_pitch_roll_deg(motion_pose(parse_motion("roll:10"), 2).orientation).z == Approx(20));
  // nod: A·sin(2πt/P); a quarter period in, the full amplitude.
  CHECK(optics::yaw_pitch_roll_deg(motion_pose(parse_motion("nod:15:4"), 1).orientation).y == Approx(15));
  CHECK(optics::yaw_pitch_roll_deg(motion_pose(parse_motion("shake:10"), 0.5).orientation).x == Approx(10));
  CHECK(motion_pose(parse_motion("still"), 3).orientation == glm::dquat(1, 0, 0, 0));
}

TEST_CASE("a bad motion is an input error that says what is accepted") {
  CHECK_THAT(error_of([] { scene::parse_motion("spin:10"); }), Contains("unknown motion 'spin'"));
  CHECK_THAT(error_of([] { scene::parse_motion("yaw"); }), Contains("expected yaw:DEG_PER_S"));
  CHECK_THAT(error_of([] { scene::parse_motion("yaw:fast"); }), Contains("'fast' is not a finite number"));
  CHECK_THAT(error_of([] { scene::parse_motion("yaw:nan"); }), Contains("is not a finite number"));
  CHECK_THAT(error_of([] { scene::parse_motion("yaw:10:2"); }), Contains("only nod and shake take a period"));
  CHECK_THAT(error_of([] { scene::parse_motion("nod:10:0"); }), Contains("period must be a positive"));
  CHECK_THAT(error_of([] { scene::parse_motion("nod:120"); }), Contains("at most 90 degrees"));
}

TEST_CASE("a pose path interpolates between its rows and holds its ends") {
  const auto p = scene::PosePath::parse(
      "# a turn\nt_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n1,100,0,0,0.70710678,0,0.70710678,0\n", "p.csv");
  REQUIRE(p.size() == 2);
  CHECK(p.at(0.5).position_mm.x == Approx(50));
  CHECK(optics::yaw_pitch_roll_deg(p.at(0.5).orientation).x == Approx(45).margin(1e-6));
  CHECK(p.at(-1).position_mm.x == 0);
  CHECK(p.at(5).position_mm.x == 100);
}

TEST_CASE("bad pose paths are input errors naming the file and line") {
  auto err = [](const std::string& text) { return error_of([&] { scene::PosePath::parse(text, "p.csv"); }); };
  CHECK_THAT(err("0,0,0,0,1,0,0\n"), Contains("p.csv:1:1: error: 7 columns"));
  CHECK_THAT(err("0,0,0,0,1,0,0,0\n1,0,0,0,1,0\n"), Contains("p.csv:2:1: error: 6 columns where the file has 8"));
  CHECK_THAT(err("0,0,0,0,1,0,0,0\n0,0,0,0,1,0,0,0\n"), Contains("p.csv:2:1: error: time 0"));
  CHECK_THAT(err("1,0,0,0,1,0,0,0\n0.5,0,0,0,1,0,0,0\n"), Contains("must increase strictly"));
  CHECK_THAT(err("0,0,0,0,2,0,0,0\n"), Contains("p.csv:1:1: error: the quaternion (2.000000, 0.000000, 0.000000, 0.000000) has length 2"));
  CHECK_THAT(err("0,0,0,0,nan,0,0,0\n"), Contains("p.csv:1:9: error: expected a finite number, got 'nan'"));
  CHECK_THAT(err("t,x,y\n0,0,0\n"), Contains("p.csv:1:1: error: header 't,x,y' is not"));
  CHECK_THAT(err("# nothing\n\n"), Contains("p.csv: error: no records"));
  CHECK_THAT(err("0,0,,0,1,0,0,0\n"), Contains("p.csv:1:5: error: expected a finite number, got ''"));
  // A file of many broken lines gets 20 errors and a note, not one error a line.
  std::string many = "0,0,0,0,1,0,0,0\n";
  for (int i = 0; i < 1000; ++i) many += "1\n";
  const std::string e = err(many);
  CHECK(std::count(e.begin(), e.end(), '\n') == 21);
  CHECK_THAT(e, Contains("p.csv:21: note: too many errors; the rest of the file is not checked"));
}

TEST_CASE("a gaze path gives both eyes or each its own and must stay on the image") {
  const auto both = scene::GazePath::parse("t_s,u,v\n0,0.2,0.4\n2,0.6,0.8\n", "g.csv");
  CHECK(both.at(1)[0].x == Approx(0.4));
  CHECK(both.at(1)[1].y == Approx(0.6));
  const auto each = scene::GazePath::parse("0,0.1,0.2,0.3,0.4\n", "g.csv");
  CHECK(each.at(0)[0] == glm::dvec2(0.1, 0.2));
  CHECK(each.at(0)[1] == glm::dvec2(0.3, 0.4));
  CHECK_THAT(error_of([] { scene::GazePath::parse("0,0.5,1.5\n", "g.csv"); }),
             Contains("g.csv:1:1: error: the gaze must lie on the image"));
  CHECK_THAT(error_of([] { scene::GazePath::parse("0,0.5\n", "g.csv"); }), Contains("2 columns, expected"));
  CHECK_THAT(error_of([] { scene::GazePath::read("/nonexistent/gaze.csv"); }), Contains("/nonexistent/gaze.csv"));
}

TEST_CASE("the frame source times frames by the frame rate and takes one head motion") {
  graph::FrameSourceOptions o;
  o.fps = 50;
  o.motion = "yaw:100";
  const graph::FrameSource s(o);
  const graph::FrameInputs f = s.frame(25);
  CHECK(f.time_s == Approx(0.5));
  REQUIRE(f.head);
  CHECK(optics::yaw_pitch_roll_deg(f.head->orientation).x == Approx(50));
  CHECK_FALSE(f.gaze[0]);
  CHECK_FALSE(graph::FrameSource(graph::FrameSourceOptions{}).frame(3).head);  // the rest pose: the graph as written
  o.pose_path = "poses.csv";
  CHECK_THAT(error_of([&] { graph::FrameSource x(o); }), Contains("give one head motion"));
  graph::FrameSourceOptions bad;
  bad.fps = 0;
  CHECK_THAT(error_of([&] { graph::FrameSource x(bad); }), Contains("--fps must be"));
}
