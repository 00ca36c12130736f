// yaml-cpp helpers that keep source locations, shared by every YAML reader (graphs, profiles, scenes).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"
#include "core/read_file.hpp"

namespace vrg {

SourceLoc loc_of(const YAML::Node& node, const std::string& file);

// Parses `text`, which must hold one YAML document; on a syntax error or a second document reports it at its line
// and column and returns an undefined node.
YAML::Node parse_yaml(const std::string& text, const std::string& file, Diagnostics& diag);

// What follows the first YAML document of a text: nothing, a second document, or text that starts no document at all
// (a stray ','); `mark` is where that starts, `first` where the first document does.
struct RestOfStream {
  enum class Kind { nothing, document, unreadable } kind = Kind::nothing;
  YAML::Mark mark, first;
};
RestOfStream rest_of_stream(const std::string& text);

// Reads a whole regular file of at most max_bytes (core/read_file.hpp); a missing, unreadable, oversized or not
// regular file (a folder, FIFO or device) is reported against the path.
std::optional<std::string> read_text_file(const std::string& path, Diagnostics& diag,
                                          size_t max_bytes = kMaxTextFileBytes);

// Reads and parses a file; a missing or unreadable file is reported against the path.
YAML::Node load_yaml_file(const std::string& path, Diagnostics& diag);

// Reports every key of `map` not in `allowed` (with a did-you-mean) and every duplicate key.
void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& what, Diagnostics& diag);

std::string yaml_kind(const YAML::Node& node);  // "a mapping", "a list", "a scalar", "null"

// Scalar conversions that report instead of throwing.
std::optional<std::string> as_string(const YAML::Node& n, const std::string& file, const std::string& what,
                                     Diagnostics& diag);
std::optional<double> as_number(const YAML::Node& n, const std::string& file, const std::string& what,
                                Diagnostics& diag);
std::optional<long long> as_integer(const YAML::Node& n, const std::string& file, const std::string& what,
                                    Diagnostics& diag);

// Parses a scalar or flow sequence given on the command line (`--set k=v`); text that is not YAML stays a string.
// A second YAML document in it is reported at `loc`.
YAML::Node parse_yaml_value(const std::string& text, const SourceLoc& loc, Diagnostics& diag);
YAML::Node parse_yaml_value(const std::string& text);  // for tests: problems are not reported

}  // namespace vrg
