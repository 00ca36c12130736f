// The classes of bad input of docs/reliability.md, end to end through the tools: what reaches the user, with which
// exit status, and what is left on disk.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace vrg::test;

namespace {

// Runs the signal probe (tests/support/signal_probe.cpp) without a shell, so its own end is what is seen.
int probe(const std::string& mode, int sig, const fs::path& file) {
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string s = std::to_string(sig);
    ::execl(SIGNAL_PROBE_EXE, SIGNAL_PROBE_EXE, mode.c_str(), s.c_str(), file.c_str(), nullptr);
    _exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFSIGNALED(status) ? WTERMSIG(status) : -WEXITSTATUS(status);
}

// configs/graphs/demo.yaml at 32x16: outputs blurred (rgba16f) and preview (rgba8).
const std::string kDemo = [] {
  const fs::path p = temp_dir("bad_input_graph") / "demo.yaml";
  write_text(p, "vrgraph: 1\npasses:\n  - {name: star, type: pattern, out: {dst: star}, params: {size: [32, 16]}}\n"
                "  - {name: blur, type: gaussian, in: {src: star}, out: {dst: blurred}}\n"
                "  - {name: preview, type: convert, in: {src: blurred}, out: {dst: preview}}\noutputs: [blurred, preview]\n");
  return p.string();
}();

}  // namespace

TEST_CASE("a device a FIFO and a folder are refused as a graph with exit 2, without reading them") {
  const fs::path dir = temp_dir("special");
  REQUIRE(::mkfifo((dir / "fifo.yaml").c_str(), 0600) == 0);
  for (const std::string& path : {std::string("/dev/zero"), (dir / "fifo.yaml").string()}) {
    const Result r = vrgraph("check " + path);  // a plain read would never end
    INFO(r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find(path + ": error: cannot read file: it is not a regular file (a FIFO, socket or device)") !=
          std::string::npos);
  }
  const Result r = vrgraph("check " + dir.string());
  CHECK(r.status == 2);
  CHECK(r.out.find(dir.string() + ": error: cannot read file: it is a folder, not a file") != std::string::npos);
}

TEST_CASE("an output that cannot be written leaves every output of the run as it was") {
  const fs::path dir = temp_dir("batch");
  write_text(dir / "blurred.exr", "the good file");
  fs::create_directories(dir / "preview.png");  // the preview of the second output cannot be written
  const Result r = vrgraph("run " + kDemo + " --preview --out-dir " + dir.string());
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(r.out.find("cannot write '" + (dir / "preview.png").string() + "': it is a folder") != std::string::npos);
  CHECK(read_text(dir / "blurred.exr") == "the good file");
  CHECK(listing(dir) == std::vector<std::string>{"blurred.exr", "preview.png"});  // no temporary left
  CHECK(r.out.find("wrote") == std::string::npos);
}

TEST_CASE("a temporary output file is removed on SIGINT SIGTERM and SIGHUP and the old file stays") {
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    for (const char* mode : {"atomic", "batch"}) {
      INFO(mode << ", signal " << sig);
      const fs::path dir = temp_dir("signal");
      write_text(dir / "out.exr", "the good file");
      CHECK(probe(mode, sig, dir / "out.exr") == sig);  // ended by the signal, as without the cleanup
      CHECK(read_text(dir / "out.exr") == "the good file");
      CHECK(listing(dir) == std::vector<std::string>{"out.exr"});
    }
  // Held signals (an output batch's renames) take effect once they are released.
  const fs::path dir = temp_dir("defer");
  CHECK(probe("defer", SIGTERM, dir / "marker") == SIGTERM);
  CHECK(read_text(dir / "marker") == "still running");
}

TEST_CASE("the output folder is checked before the run and created only when there is something to write") {
  const fs::path dir = temp_dir("outdir_checks");
  Result r = vrgraph("run " + kDemo + " --out-dir ''");
  CHECK(r.status == 2);
  CHECK(r.out.find("--out-dir: an empty value") != std::string::npos);
  write_text(dir / "file", "x");
  r = vrgraph("run " + kDemo + " --out-dir " + (dir / "file").string());
  CHECK(r.status == 2);
  CHECK(r.out.find("' exists and is not a folder") != std::string::npos);
  r = vrgraph("run " + kDemo + " --out-dir " + (dir / "new").string() + " --device banana");
  CHECK(r.status == 2);
  CHECK_FALSE(fs::exists(dir / "new"));
  r = vrgraph("run " + kDemo + " --out-dir " + (dir / "new").string());
  CHECK(r.status == 0);
  CHECK(listing(dir / "new") == std::vector<std::string>{"blurred.exr", "preview.exr"});
}

TEST_CASE("ambiguous bindings are exit-2 errors naming both places") {
  const fs::path dir = temp_dir("ambiguous");
  const std::string d = dir.string() + "/";
  const struct {
    std::string args, message;
  } cases[] = {
      {"run " + kDemo + " --output blurred=" + d + "x.exr --output preview=" + d + "x.exr",
       "'" + d + "x.exr' would be written twice: by --output blurred=" + d + "x.exr and by --output preview=" + d + "x.exr"},
      {"run " + kDemo + " --output blurred=" + d + "a.exr --output preview=" + d + "a.png --preview",
       "would be written twice: by the preview of --output blurred=" + d + "a.exr and by --output preview="},
      {"run " + kDemo + " --output blurred=" + d + "a.exr --output blurred=" + d + "b.exr",
       "output 'blurred' is bound twice: by --output blurred=" + d + "a.exr and by --output blurred=" + d + "b.exr"},
      {"run " + src("configs/graphs/blur.yaml") + " --input frame=" + d + "a.exr --input frame=" + d + "b.exr",
       "input 'frame' is bound twice: by --input frame=" + d + "a.exr and by --input frame=" + d + "b.exr"},
      {"check " + kDemo + " --set blur.sigma=1 --set blur.sigma=2",
       "'blur.sigma' is set twice: by --set blur.sigma=1 and by --set blur.sigma=2"},
  };
  for (const auto& c : cases) {
    const Result r = vrgraph(c.args);
    INFO(c.args << "\n" << r.out);
    CHECK(r.status == 2);
    CHECK(r.out.find(c.message) != std::string::npos);
  }
  CHECK(listing(dir).empty());
  const Result o = vrgraph("optics rift_cv1 --set ipd_mm=60 --set display.ipd_mm=70");
  CHECK(o.status == 2);
  CHECK(o.out.find("'ipd_mm' is set twice: by --set ipd_mm=60 and by --set display.ipd_mm=70") != std::string::npos);
  const Result f = foveabench("--no-measure --m 0.02 --csv " + d + "t.out --json " + d + "t.out");
  CHECK(f.status == 2);
  CHECK(f.out.find("'" + d + "t.out' is also written by --csv " + d + "t.out") != std::string::npos);
  // show.* sets the display step's pass, which only --display-step adds.
  const Result s = foveabench("--no-measure --m 0.02 --set show.clamp=true");
  CHECK(s.status == 2);
  CHECK(s.out.find("--set show.clamp=true: error: the graph has no pass named 'show'") != std::string::npos);
}

TEST_CASE("names and paths that are not UTF-8 or hold terminal escapes are escaped in text and in JSON") {
  const fs::path dir = temp_dir("escape");
  const fs::path graph = dir / "g\xff\x1b[31m.yaml";
  fs::copy_file(kDemo, graph);
  Result r = vrgraph("check '" + graph.string() + "' --json");
  INFO(r.out);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["graph"] == (dir / "g\\xff\x1b[31m.yaml").string());  // JSON escapes the control character itself
  r = vrgraph("check '" + graph.string() + "' --set \"$(printf 'blur.sigma=\\033]0;x\\007')\"");
  CHECK(r.status == 2);
  CHECK(r.out.find("g\\xff\\x1b[31m.yaml") == std::string::npos);  // the --set error names the option, not the file
  CHECK(r.out.find("--set blur.sigma=\\x1b]0;x\\x07: error:") != std::string::npos);
  CHECK(r.out.find('\x1b') == std::string::npos);
  CHECK(r.out.find('\xff') == std::string::npos);
  r = vrgraph("check '" + graph.string() + "'");
  CHECK(r.status == 0);
  CHECK(r.out.find("graph " + (dir / "g\\xff\\x1b[31m.yaml").string() + ": 3 passes run") != std::string::npos);
}

TEST_CASE("run names what it wrote as the file holds it: the PNG as an 8-bit preview") {
  const fs::path dir = temp_dir("announce");
  const Result r = vrgraph("run " + kDemo + " --out-dir " + dir.string() + " --preview");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("wrote " + (dir / "blurred.exr").string() + " (32x16 rgba16f)") != std::string::npos);
  CHECK(r.out.find("wrote " + (dir / "blurred.png").string() + " (32x16 8-bit sRGB preview)") != std::string::npos);
}

TEST_CASE("foveabench bounds the m values it is asked for and prints what it cannot measure as a dash") {
  Result r = foveabench("--no-measure --m-range 0:1:1e-9");
  CHECK(r.status == 2);
  CHECK(r.out.find("--m-range 0:1:1e-9 gives 1e+09 values of m; at most 1000 (use a larger STEP)") != std::string::npos);
  std::string many = "0";
  for (int i = 1; i <= 1000; ++i) many += ",0.01";
  r = foveabench("--no-measure --m " + many);
  CHECK(r.status == 2);
  CHECK(r.out.find("--m gives 1001 values; at most 1000") != std::string::npos);
  r = foveabench("--no-measure --gaze 1,abc");  // the option named is the one given
  CHECK(r.status == 2);
  CHECK(r.out.find("--gaze 1,abc: 'abc' is not a number") != std::string::npos);
  r = foveabench("--no-measure --fps nan");  // a plain range check lets NaN through
  CHECK(r.status == 2);
  CHECK(r.out.find("--fps: must be a number from 0.001 to 10000, got nan") != std::string::npos);
  // m = 1e-6: the fovea covers the whole image, so there is no periphery to compare.
  r = foveabench("--m 1e-6 --frames 1 --warmup 0 --set display.resolution=[96,54]");
  INFO(r.out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\n1e-06 ") != std::string::npos);
  CHECK(r.out.find("nan") == std::string::npos);
  // m = 0.4 at 384x216: a 30 px fovea inside 17 px bands leaves no pixel to compare, which is not "identical"; and
  // one layer leaves no periphery. Neither prints nan, in the table or the CSV.
  const fs::path dir = temp_dir("fovea_nothing");
  for (const std::string& args : {std::string("--m 0.4"), std::string("--m 0.05 --layers 1")}) {
    r = foveabench(args + " --gaze-path " + src("configs/motion/gaze_sweep.csv") +
                   " --fps 10 --frames 2 --warmup 0 --set display.resolution=[384,216] --csv " + (dir / "g.csv").string());
    INFO(r.out);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("nan") == std::string::npos);
    CHECK(read_text(dir / "g.csv").find("nan") == std::string::npos);
    if (args == "--m 0.4") CHECK(r.out.find("identical to the full render in 0 of 2 frames") != std::string::npos);
    if (args == "--m 0.4") CHECK(r.out.find("in 2 the fovea is all blend band, with no pixel to compare") != std::string::npos);
  }
}

#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer cannot run under an address-space limit
TEST_CASE("out of memory while reading a graph names the file") {
  const fs::path dir = temp_dir("oom_yaml");
  std::string yaml = "vrgraph: 1\npasses:\n";
  while (yaml.size() < 1000000) yaml += "  - {name: p" + std::to_string(yaml.size()) + ", type: pattern, out: {dst: a}}\n";
  write_text(dir / "big.yaml", yaml + "outputs: []\n");
  const Result r = run_tool("ulimit -v 60000; " VRGRAPH_EXE, "check " + (dir / "big.yaml").string());
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(r.out.find("vrgraph: error: out of memory reading " + (dir / "big.yaml").string() + " (976.") !=
        std::string::npos);  // " (976.6 KiB of YAML)": the size is said in human units
  CHECK(r.out.find(" KiB of YAML)") != std::string::npos);
}

TEST_CASE("out of device memory names the image it could not allocate") {
  const fs::path dir = temp_dir("oom");
  write_text(dir / "g.yaml", "vrgraph: 1\nresources: {a: {format: rgba32f}}\npasses:\n"
                             "  - {name: p, type: pattern, out: {dst: a}, params: {size: [16384, 8192]}}\noutputs: [a]\n");
  const Result r = run_tool("ulimit -v 1500000; " VRGRAPH_EXE, "run " + (dir / "g.yaml").string() + " --out-dir " +
                                                                   dir.string());
  INFO(r.out);
  CHECK(r.status == 1);
  CHECK(r.out.find("vrgraph: error: out of memory: cannot allocate 2048.0 MiB of device memory for 'a memory'") !=
        std::string::npos);
}
#endif
