// Reading a whole input file without hanging or running out of memory on whatever the path names: a FIFO or a device
// (/dev/zero) would be read forever, so only regular files are read, and only up to a size limit.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace vrg {

// Graphs, profiles and other YAML or CSV inputs are small (the largest shipped is 1.4 KiB); anything larger is a
// mistake, and parsed by yaml-cpp it would take some 80 times its size in memory.
inline constexpr size_t kMaxTextFileBytes = size_t(1) << 20;

// The file's bytes, or nothing with `why` set to the reason: the OS's ("No such file or directory"),
// "it is a folder, not a file", "it is not a regular file (a FIFO, socket or device)" or "it is larger than the
// 1.0 MiB limit (5.2 MiB)".
std::optional<std::string> read_regular_file(const std::string& path, size_t max_bytes, std::string& why);

}  // namespace vrg
