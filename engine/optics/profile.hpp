// Display and headset profiles (configs/displays/*.yaml, configs/headsets/*.yaml): the physical facts every optics
// formula starts from. Loading collects every problem at FILE:LINE:COL naming the field (docs/design.md, the graph file).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"

namespace vrg::optics {

enum class DisplayKind { desktop, headset };

// The distort pass evaluates four terms on the GPU: a fifth polynomial coefficient would be used by the CPU model
// and silently dropped by the shader, so a profile may give no more.
inline constexpr size_t kMaxDistortionCoefficients = 4;

// Lens distortion as written in a headset profile (docs/distortion.md); evaluated by a later module.
struct DistortionSpec {
  std::string model = "none";             // polynomial | panotools | none
  std::vector<double> coefficients;       // polynomial: k1 .. k4 at most; panotools: a, b, c, d
  std::array<double, 3> aberration{1, 1, 1};  // per-channel radius scale s_R, s_G, s_B
};

struct DisplayProfile {
  std::string name;  // the file's stem
  std::string path;  // the file it was read from
  DisplayKind kind = DisplayKind::desktop;
  uint32_t width_px = 0, height_px = 0;  // whole screen / whole panel (both eyes)
  double width_mm = 0, height_mm = 0;    // screen or panel
  double viewer_distance_mm = 0;         // desktop: eye to screen
  double ipd_mm = 64;
  // headset
  double focal_length_mm = 0, lens_to_panel_mm = 0, eye_relief_mm = 0, lens_separation_mm = 0, lens_diameter_mm = 0;
  DistortionSpec distortion;
};

// `--set display.KEY=VALUE` (KEY may be `distortion.FIELD`): applied to the YAML before validation, so an override
// gets exactly the checks a file gets, reported at `loc`.
struct ProfileOverride {
  std::string key;
  YAML::Node value;
  SourceLoc loc;
};

const char* display_kind_name(DisplayKind k);  // "desktop" | "headset"

// NAME is looked up as DIR/displays/NAME.yaml, then DIR/headsets/NAME.yaml, for each DIR of `config_dirs` in order;
// anything containing '/' or ending in .yaml/.yml is a path. `name_loc` is where the name was written (a graph's
// `display:` key, or the command line) and locates the unknown-profile error. Returns nullopt after any error.
std::optional<DisplayProfile> load_profile(const std::string& name_or_path, const std::vector<std::string>& config_dirs,
                                           Diagnostics& diag, const SourceLoc& name_loc = {"<command line>", 0, 0});
std::optional<DisplayProfile> load_profile(const std::string& name_or_path, const std::vector<std::string>& config_dirs,
                                           const std::vector<ProfileOverride>& overrides, Diagnostics& diag,
                                           const SourceLoc& name_loc = {"<command line>", 0, 0});

// Validates a profile given as YAML text (`file` names it in messages); what load_profile does after reading.
std::optional<DisplayProfile> parse_profile(const std::string& yaml_text, const std::string& file,
                                            const std::vector<ProfileOverride>& overrides, Diagnostics& diag);

// Every profile name found in the config dirs (sorted, each once).
std::vector<std::string> profile_names(const std::vector<std::string>& config_dirs);

}  // namespace vrg::optics
