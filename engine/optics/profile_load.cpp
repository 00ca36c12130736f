// Finding a profile by name in the config dirs (configs/displays, configs/headsets), or by path.
#include <algorithm>
#include <filesystem>

#include "core/spelling.hpp"
#include "core/text.hpp"
#include "core/yaml_util.hpp"
#include "optics/profile.hpp"

namespace vrg::optics {
namespace {

namespace fs = std::filesystem;

const char* const kProfileFolders[] = {"displays", "headsets"};

bool is_path(const std::string& s) {
  auto ends_with = [&](const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return s.find('/') != std::string::npos || ends_with(".yaml") || ends_with(".yml");
}

std::optional<std::string> find_profile(const std::string& name, const std::vector<std::string>& config_dirs) {
  for (const std::string& dir : config_dirs)
    for (const char* folder : kProfileFolders) {
      const fs::path p = fs::path(dir) / folder / (name + ".yaml");
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) return p.string();
    }
  return std::nullopt;
}

std::string unknown_profile_message(const std::string& name, const std::vector<std::string>& config_dirs) {
  const std::vector<std::string> names = profile_names(config_dirs);
  std::string m = "unknown display profile '" + name + "'" + did_you_mean(name, names);
  if (names.empty()) return m + "; no profiles found under " + join(config_dirs, ", ") + " (displays/, headsets/)";
  return m + "; profiles: " + join(names, ", ");
}

}  // namespace

std::vector<std::string> profile_names(const std::vector<std::string>& config_dirs) {
  std::vector<std::string> names;
  for (const std::string& dir : config_dirs)
    for (const char* folder : kProfileFolders) {
      std::error_code ec;
      for (fs::directory_iterator it(fs::path(dir) / folder, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec) && it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
    }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::optional<DisplayProfile> load_profile(const std::string& name_or_path, const std::vector<std::string>& config_dirs,
                                           Diagnostics& diag, const SourceLoc& name_loc) {
  return load_profile(name_or_path, config_dirs, {}, diag, name_loc);
}

std::optional<DisplayProfile> load_profile(const std::string& name_or_path, const std::vector<std::string>& config_dirs,
                                           const std::vector<ProfileOverride>& overrides, Diagnostics& diag,
                                           const SourceLoc& name_loc) {
  std::optional<std::string> path = is_path(name_or_path) ? std::optional(name_or_path)
                                                          : find_profile(name_or_path, config_dirs);
  if (!path) {
    diag.error(name_loc, unknown_profile_message(name_or_path, config_dirs));
    return std::nullopt;
  }
  const std::optional<std::string> text = read_text_file(*path, diag);
  if (!text) return std::nullopt;
  std::optional<DisplayProfile> p = parse_profile(*text, *path, overrides, diag);
  if (p) p->name = fs::path(*path).stem().string();
  return p;
}

}  // namespace vrg::optics
