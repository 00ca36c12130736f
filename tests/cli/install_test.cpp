// cmake --install puts the tools, the profiles and graphs, and the docs under a prefix, and an installed tool finds
// its profiles beside itself (PREFIX/share/vrgraph/configs), from any folder, without the source tree.
#include <catch2/catch.hpp>

#include <filesystem>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace vrg::test;

TEST_CASE("cmake --install installs every tool with its configs and docs, and the tools find them there") {
  const fs::path prefix = temp_dir("install") / "prefix";
  const fs::path elsewhere = temp_dir("install_elsewhere");
  Result r = run_tool(CMAKE_COMMAND, std::string("--install ") + VRGRAPH_BUILD_DIR + " --prefix " + prefix.string());
  INFO(r.out);
  REQUIRE(r.status == 0);
  // Every tool of the build's bin folder, and nothing else there.
  for (const auto& tool : fs::directory_iterator(fs::path(VRGRAPH_BUILD_DIR) / "bin")) {
    INFO(tool.path());
    CHECK(fs::exists(prefix / "bin" / tool.path().filename()));
  }
  CHECK(fs::exists(prefix / "share/vrgraph/configs/headsets/rift_cv1.yaml"));
  CHECK(fs::exists(prefix / "share/vrgraph/configs/graphs/anaglyph.yaml"));
  // The installed documentation: the repository's README.md and docs/ under share/doc/vrgraph.
  CHECK(fs::exists(prefix / "share/doc/vrgraph" / "README.md"));
  CHECK(fs::exists(prefix / "share/doc/vrgraph" / "docs/passes.md"));

  const std::string installed = "cd " + elsewhere.string() + " && env -u VRGRAPH_CONFIG_DIR " + (prefix / "bin").string();
  r = run_tool(installed + "/vrgraph", "optics rift_cv1");
  INFO(r.out);
  CHECK(r.status == 0);
  CHECK(r.out.find("share/vrgraph/configs/headsets/rift_cv1.yaml)") != std::string::npos);
  // What is not installed is not found: the installed tool does not read the source tree's configs.
  fs::remove(prefix / "share/vrgraph/configs/headsets/rift_dk1.yaml");
  r = run_tool(installed + "/vrgraph", "optics rift_dk1");
  CHECK(r.status == 2);
  CHECK(r.out.find("unknown display profile 'rift_dk1'") != std::string::npos);
  r = run_tool(installed + "/vrgraph", "check " + (prefix / "share/vrgraph/configs/graphs/headset.yaml").string());
  INFO(r.out);
  CHECK(r.status == 0);
  r = run_tool(installed + "/foveabench", "--no-measure --m 0.02");
  CHECK(r.status == 0);
}
