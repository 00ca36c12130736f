// Where the running program lives, so an installed tool can find the files installed beside it.
#pragma once

#include <filesystem>

namespace vrg {

// The folder holding the running executable (/proc/self/exe, symbolic links resolved); empty when unknown.
std::filesystem::path program_folder();

// True when `path` is `folder` or lies inside it (both made absolute and normalised, not resolved).
bool path_is_within(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace vrg
