// What check, run and bench share: load the graph, apply --set, bind --input files, compile.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graph/frame_source.hpp"
#include "graph/graph_desc.hpp"
#include "graph/plan.hpp"
#include "io/image.hpp"

namespace vrg::tool {

struct GraphArgs {
  std::string graph;
  std::vector<std::string> sets;
  std::vector<std::string> inputs;  // NAME=FILE
  // What the command plans for besides the graph: outputs read back every frame, outputs written into images the
  // caller owns (check --swapchain).
  bool readback_every_frame = false;
  std::vector<std::string> swapchains;  // OUTPUT=FORMAT
  std::string profile;                  // replaces the graph's `display:` (hmdview --profile); empty: the graph's
  std::map<std::string, graph::ImportDesc> imports;  // outputs into the caller's images (hmdview's swapchain)
};

// The motion options of the commands that run live frames (docs/live.md).
struct MotionArgs {
  graph::FrameSourceOptions source;
  std::string motion, pose_path, gaze_path, tracker;  // empty: not given
  graph::FrameSourceOptions options() const;
};

struct GraphSession {
  graph::GraphDesc desc;
  graph::Plan plan;
  std::map<std::string, io::ImageF> input_images;
};

// Throws InputError with every problem found. With `read_pixels` false only the inputs' headers are read.
GraphSession open_graph(const GraphArgs& args, bool read_pixels);

// Splits NAME=FILE; a malformed argument is an InputError naming the option.
std::pair<std::string, std::string> split_binding(const std::string& text, const std::string& option,
                                                  const std::string& form = "NAME=FILE");

// Fills every unbound input with seeded white noise of its planned size (bench without --input).
std::vector<std::string> fill_missing_inputs(GraphSession& s);

}  // namespace vrg::tool
