// What the CLI tests share: running a tool as a user would, with its exit status and its output.
#pragma once

#include <filesystem>
#include <string>

#include "../support/temp_dir.hpp"  // temp_dir, read_text, write_text, listing

namespace vrg::test {

struct Result {
  int status;       // the exit status (the shell gives 128 + N for a tool ended by signal N)
  std::string out;  // stdout and stderr together
};

// Runs `exe args` through the shell (so args may hold redirections and quoting).
Result run_tool(const std::string& exe, const std::string& args);
Result vrgraph(const std::string& args);
Result foveabench(const std::string& args);

std::string src(const std::string& rel);  // a path in the source tree

}  // namespace vrg::test
