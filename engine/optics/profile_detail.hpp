// Internal to the profile reader: the accepted keys, and where each `--set display.KEY` override came from.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "optics/profile.hpp"

namespace vrg::optics::detail {

// "ipd_mm" or "distortion.model" -> the --set that wrote it, so its errors point at the command line.
using OverrideLocs = std::map<std::string, SourceLoc>;

// The keys a profile of `kind` accepts; every key of either kind when the kind is unknown.
std::vector<std::string> profile_keys(std::optional<DisplayKind> kind);
const std::vector<std::string>& distortion_keys();
std::optional<DisplayKind> parse_kind(const std::string& text);

// Writes the overrides into `root` (a mapping) before validation; unknown keys are reported at their --set.
void apply_profile_overrides(YAML::Node& root, const std::vector<ProfileOverride>& overrides, OverrideLocs& where,
                             Diagnostics& diag);

}  // namespace vrg::optics::detail
