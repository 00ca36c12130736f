// Where the head is and where the eyes look at a given time: the built-in motions (`--motion`) and the path files
// (`--pose-path`, `--gaze-path`) of live frames (docs/live.md). Poses are optics::HeadPose (the head in the scene
// viewer's rest frame); a gaze is a point of each eye's image in normalised coordinates, u right and v down in
// [0, 1]. Times are seconds from the first frame.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "optics/head_pose.hpp"

namespace vrg::scene {

// yaw:DEG_PER_S, pitch:DEG_PER_S, roll:DEG_PER_S (constant rates; positive yaw turns left, positive pitch looks
// up), nod:AMPLITUDE_DEG[:PERIOD_S] and shake:AMPLITUDE_DEG[:PERIOD_S] (sinusoidal pitch and yaw, default period
// 2 s), still.
struct Motion {
  enum class Kind { still, yaw, pitch, roll, nod, shake } kind = Kind::still;
  double value = 0;     // deg/s for the rates, degrees for the amplitudes
  double period_s = 2;  // nod and shake
};

// Throws vrg::InputError naming `--motion SPEC` and what is accepted.
Motion parse_motion(const std::string& spec);
optics::HeadPose motion_pose(const Motion& m, double t_s);

// A pose path: rows `t_s,x_mm,y_mm,z_mm,qw,qx,qy,qz` with strictly increasing times and unit quaternions (within
// 1e-3, then normalised). Between rows: linear in position, slerp in orientation; before the first row and after
// the last, the end rows hold.
class PosePath {
 public:
  // Throws vrg::InputError with every problem at FILE:LINE:COL.
  static PosePath read(const std::string& path);
  static PosePath parse(const std::string& text, const std::string& file);
  optics::HeadPose at(double t_s) const;
  size_t size() const { return times_.size(); }

 private:
  std::vector<double> times_;
  std::vector<optics::HeadPose> poses_;
};

// A gaze path: rows `t_s,u,v` (both eyes) or `t_s,u_left,v_left,u_right,v_right`, strictly increasing times, every
// coordinate in [0, 1] (on the image). Linear between rows; the end rows hold outside them.
class GazePath {
 public:
  static GazePath read(const std::string& path);
  static GazePath parse(const std::string& text, const std::string& file);
  std::array<glm::dvec2, 2> at(double t_s) const;  // left, right
  size_t size() const { return times_.size(); }

 private:
  std::vector<double> times_;
  std::vector<std::array<glm::dvec2, 2>> gaze_;
};

}  // namespace vrg::scene
