// The vrgraph subcommands (docs/design.md, command-line contract). Each returns the exit status.
#pragma once

#include <string>
#include <vector>

#include "graph_session.hpp"

namespace vrg::tool {

struct RunArgs {
  GraphArgs graph;
  MotionArgs motion;
  bool every_frame = false;       // run: write every frame's outputs, numbered
  int frames_in_flight = 2;
  std::string recording = "when-changed";  // when-changed | every-frame (docs/live.md)
  std::vector<std::string> outputs;  // NAME=FILE
  std::string out_dir = "out";
  int frames = 1;
  int warmup = 3;
  std::string device = "auto";
  bool timings = false;
  bool wall_clock = false;  // bench: time every step by submit-to-fence wall clock
  bool preview = false;  // also write NAME.png next to every NAME.exr
  bool json = false;
};

struct TradeoffArgs {
  GraphArgs graph;
  std::string pass;
  std::string reference;              // K=V[,K=V]: the exact setting the others are compared with
  std::vector<std::string> settings;  // each K=V[,K=V]
  std::string sweep;                  // K=V1,V2,...: the reference and every setting at each value (empty: none)
  int frames = 5, warmup = 1;
  std::string device = "auto";
  std::string csv, plot;
};

int cmd_check(const GraphArgs& args, bool json);
int cmd_tradeoff(const TradeoffArgs& args);
int cmd_run(const RunArgs& args);
int cmd_bench(const RunArgs& args);
int cmd_passes(bool json, bool markdown);

// Runs the check for validation messages a command left behind (every test run has validation on).
int finish_with_validation(int status, int validation_errors);

}  // namespace vrg::tool
