// Running the tools end to end from the CLI tests: exit status and output, source paths, scratch folders.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

namespace vrg::cli_test {

struct Result {
  int status;
  std::string out;  // stdout and stderr together
};

inline Result run_tool(const std::string& exe, const std::string& args) {
  const std::string cmd = exe + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

inline Result vrgraph(const std::string& args) { return run_tool(VRGRAPH_EXE, args); }
inline Result foveabench(const std::string& args) { return run_tool(FOVEABENCH_EXE, args); }

inline std::string src(const std::string& rel) { return std::string(VRGRAPH_SOURCE_DIR) + "/" + rel; }

inline std::filesystem::path temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("vrgraph_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace vrg::cli_test
