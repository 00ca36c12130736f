// hmdview's display loop (docs/hmdview.md): the compiled graph drawn into the window's swapchain every frame with
// the head pose predicted for the frame's display time, rotational timewarp just before the distortion, frame
// statistics, screenshots, the swapchain recreated on resize, minimise and out-of-date, and the graph reloaded when
// its file changes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "head_input.hpp"

namespace vrg::hmdview {

struct HmdviewArgs {
  std::string graph;                 // empty: configs/graphs/headset_layered.yaml
  std::string profile;               // replaces the graph's display profile
  std::vector<std::string> sets;
  std::string output;                // the graph output shown; empty: the graph's first output
  std::string monitor;               // fullscreen on it
  std::string window;                // WxH
  HeadInputOptions head;
  bool timewarp = true;
  std::string present = "fifo";
  int frames = 0;                    // stop after this many; 0: until the window closes
  std::string stats_csv;
  std::vector<std::string> screenshots;  // FRAME=FILE.png
  bool watch = false;
  std::string device = "auto";
  int frames_in_flight = 2;
  double fps = 0;  // the frame clock's rate with --as-fast-as-possible; 0: the monitor's refresh
};

// Returns the exit status; throws vrg::InputError (2) and vrg::RuntimeFailure (1) like the other tools.
int run_hmdview(const HmdviewArgs& args);

}  // namespace vrg::hmdview
