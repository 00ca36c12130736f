#include "run_tool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vrg::test {

Result run_tool(const std::string& exe, const std::string& args) {
  const std::string cmd = exe + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("popen failed: " + cmd);
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

Result vrgraph(const std::string& args) { return run_tool(VRGRAPH_EXE, args); }
Result foveabench(const std::string& args) { return run_tool(FOVEABENCH_EXE, args); }

std::string src(const std::string& rel) { return std::string(VRGRAPH_SOURCE_DIR) + "/" + rel; }

}  // namespace vrg::test
