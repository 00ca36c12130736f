// What the end-to-end tests share: running a tool and capturing what it prints, paths into the source tree,
// temporary folders.
#pragma once

#include <filesystem>
#include <string>

namespace vrg::test {

struct Result {
  int status;
  std::string out;  // stdout and stderr together
};

Result run_tool(const std::string& exe, const std::string& args);
inline Result vrgraph(const std::string& args) { return run_tool(VRGRAPH_EXE, args); }
inline Result foveabench(const std::string& args) { return run_tool(FOVEABENCH_EXE, args); }

inline std::string src(const std::string& rel) { return std::string(VRGRAPH_SOURCE_DIR) + "/" + rel; }
std::filesystem::path temp_dir(const std::string& name);
void write_text(const std::filesystem::path& p, const std::string& text);

}  // namespace vrg::test
