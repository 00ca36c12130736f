// The classes of bad input of docs/reliability.md, each pinned as a class: every place a graph names something,
// every list it writes, every file it reads, every ambiguity it could hide, every size it could derive.
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../support/temp_dir.hpp"
#include "core/json_text.hpp"
#include "core/out_of_memory.hpp"
#include "core/printable.hpp"
#include "core/read_file.hpp"
#include "fake_passes.hpp"
#include "graph/context.hpp"
#include "graph/limits.hpp"
#include "graph/loader.hpp"
#include "graph/names.hpp"
#include "graph/overrides.hpp"
#include "graph/report.hpp"
#include "io/exr.hpp"
#include "io/image.hpp"
#include "optics/gaussian.hpp"
#include "passes/builtin.hpp"

using namespace vrg;
namespace fs = std::filesystem;

using vrg::test::temp_dir;

namespace {

std::string compile_errors(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  Diagnostics d;
  auto plan = graph::compile_graph_text(yaml, "g.yaml", sets, passes::builtin_registry(), d);
  CHECK_FALSE(plan);
  return d.format();
}

std::string fake_errors(const std::string& yaml) {
  Diagnostics d;
  CHECK_FALSE(test::compile_text(yaml, d));
  return d.format();
}

}  // namespace

// A pattern blurred by a `gaussian` pass named b, for --set checks.
const std::string kBlurGraph =
    "vrgraph: 1\npasses:\n  - {name: p, type: pattern, out: {dst: a}, params: {size: [8, 8]}}\n"
    "  - {name: b, type: gaussian, in: {src: a}, out: {dst: o}}\noutputs: [o]\n";

TEST_CASE("a name with a reserved or unprintable character is refused in every place a graph names something") {
  const struct {
    std::string name, problem;
  } bad[] = {
      {"blur.tmp", "contains '.', which is reserved for the images a pass makes itself (PASS.NAME)"},
      {"panel:present", "contains ':', which is reserved for the resources and passes vrgraph inserts (NAME:WHAT)"},
      {"a=b", "contains '='; names are letters, digits, '_' and '-'"},
      {"\"a b\"", "contains ' '; names are letters, digits, '_' and '-'"},
      {"\"\\e[31m\"", "contains a byte that is not printable ASCII"},
      {std::string(graph::kMaxNameLength + 1, 'x'), "characters long; names have at most 64"},
  };
  for (const auto& b : bad) {
    const std::vector<std::pair<std::string, std::string>> places = {
        {"  - {name: " + b.name + ", type: source, out: {dst: x}}", "pass name"},
        {"  - {name: p, type: filter, in: {src: " + b.name + "}, out: {dst: y}}", "resource name"},
        {"inputs: [" + b.name + "]", "input name"},
        {"resources: {" + b.name + ": {}}", "resource name"},
        {"outputs: [" + b.name + "]", "output name"}};
    std::string yaml = "vrgraph: 1\npasses:\n";
    for (const auto& [line, what] : places) yaml += line + "\n";
    Diagnostics d;
    graph::parse_graph(yaml, "g.yaml", d);
    const std::string text = d.format();
    INFO(text);
    // Each place reports the name at its own line and column.
    for (size_t i = 0; i < places.size(); ++i) {
      const std::string at = "g.yaml:" + std::to_string(i + 3) + ":" +
                             std::to_string(places[i].first.find(b.name) + 1) + ": error: " + places[i].second;
      CHECK(text.find(at) != std::string::npos);
    }
    CHECK(text.find(b.problem) != std::string::npos);
  }
  // A slot's resource and an empty name.
  Diagnostics d;
  graph::parse_graph("vrgraph: 1\npasses:\n  - {name: \"\", type: filter, in: {src: a.b}, out: {dst: \"\"}}\n"
                     "outputs: []\n", "g.yaml", d);
  const std::string text = d.format();
  INFO(text);
  CHECK(text.find("g.yaml:3:12: error: pass name is empty") != std::string::npos);
  CHECK(text.find("g.yaml:3:40: error: resource name 'a.b' contains '.'") != std::string::npos);
  CHECK(text.find("g.yaml:3:57: error: resource name is empty") != std::string::npos);
  CHECK(graph::name_problem("left_eye-2").empty());
}

TEST_CASE("every image the compiler plans has its own name, across outputs scratch images and histories") {
  std::string text = fake_errors("vrgraph: 1\npasses:\n  - {name: c, type: clash}\n"
                                 "  - {name: p, type: probe, in: {src: c.tmp}}\noutputs: []\n");
  // The loader refuses the reference to c.tmp; without it the pass type's own clash is what remains.
  CHECK(text.find("resource name 'c.tmp' contains '.'") != std::string::npos);
  Diagnostics d;
  const graph::GraphDesc g = graph::parse_graph("vrgraph: 1\npasses:\n  - {name: c, type: clash}\noutputs: []\n", "g.yaml", d);
  graph::GraphDesc kept = g;
  kept.outputs.push_back({"c.tmp", {"g.yaml", 4, 1}});  // as if the pass's unnamed output were a root
  CHECK_FALSE(graph::compile_graph(kept, test::fake_registry(), {}, d));
  text = d.format();
  INFO(text);
  CHECK(text.find("the name 'c.tmp' is used twice: by the output image at line 3 (from pass 'c') and by the scratch "
                  "image here (scratch of pass 'c')") != std::string::npos);
  text = fake_errors("vrgraph: 1\npasses:\n  - {name: t, type: twice, out: {dst: x}}\noutputs: [x]\n");
  INFO(text);
  CHECK(text.find("the name 't.state' is used twice: by the scratch image at line 3") != std::string::npos);
  CHECK(text.find("and by the history image here") != std::string::npos);
}

TEST_CASE("every list a graph writes has a limit with an error saying so") {
  std::string many_passes = "vrgraph: 1\npasses:\n", many_inputs = "vrgraph: 1\ninputs: [";
  for (size_t i = 0; i <= graph::kMaxPasses; ++i) many_passes += "  - {name: p" + std::to_string(i) + ", type: source}\n";
  for (size_t i = 0; i <= graph::kMaxDeclared; ++i) many_inputs += (i ? ", i" : "i") + std::to_string(i);
  Diagnostics d;
  graph::parse_graph(many_passes + "outputs: []\n", "g.yaml", d);
  CHECK(d.format() == "g.yaml:3:3: error: the graph has 1001 passes; at most 1000 are allowed\n");
  Diagnostics d2;
  graph::parse_graph(many_inputs + "]\npasses: []\noutputs: []\n", "g.yaml", d2);
  CHECK(d2.format() == "g.yaml:2:9: error: the graph has 1001 inputs; at most 1000 are allowed\n");
  // A pass's bindings and parameters too: a YAML alias repeats one mapping in every pass, so 1000 passes sharing a
  // mapping of 20,000 slots used to take gigabytes.
  std::string slots = "{", params = "{";
  for (size_t i = 0; i <= graph::kMaxPassEntries; ++i) {
    slots += (i ? ", s" : "s") + std::to_string(i) + ": x";
    params += (i ? ", k" : "k") + std::to_string(i) + ": 1";
  }
  Diagnostics d3;
  graph::parse_graph("vrgraph: 1\npasses:\n  - {name: a, type: source, in: &S " + slots + "}, params: " + params +
                         "}}\n  - {name: b, type: source, in: *S}\noutputs: []\n",
                     "g.yaml", d3);
  INFO(d3.format());
  CHECK(d3.error_count() == 3);
  CHECK(d3.format().find("the graph has 257 bindings in 'in' of pass 'a'; at most 256 are allowed") != std::string::npos);
  CHECK(d3.format().find("the graph has 257 parameters in pass 'a'; at most 256 are allowed") != std::string::npos);
  CHECK(d3.format().find("the graph has 257 bindings in 'in' of pass 'b'") != std::string::npos);
  // `--set display.KEY` and `--set scene.KEY` set the profile and the scene, so no pass can take those names.
  Diagnostics d5;
  graph::parse_graph("vrgraph: 1\npasses:\n  - {name: display, type: source}\noutputs: []\n", "g.yaml", d5);
  CHECK(d5.format() == "g.yaml:3:12: error: pass name 'display' is reserved: --set display.KEY sets the display "
                       "profile, so no pass of that name could be set\n");
  // One name given n times: n - 1 errors, each naming the first, not one for every pair.
  std::string same = "vrgraph: 1\npasses:\n";
  for (int i = 0; i < 50; ++i) same += "  - {name: p, type: source}\n";
  Diagnostics d4;
  graph::parse_graph(same + "outputs: []\n", "g.yaml", d4);
  CHECK(d4.error_count() == 49);
}

TEST_CASE("only regular files are read and only up to the size limit") {
  const fs::path dir = temp_dir("files");
  std::string why;
  CHECK_FALSE(read_regular_file(dir.string(), kMaxTextFileBytes, why));
  CHECK(why == "it is a folder, not a file");
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);  // no writer: a plain read would block forever
  CHECK_FALSE(read_regular_file((dir / "fifo").string(), kMaxTextFileBytes, why));
  CHECK(why == "it is not a regular file (a FIFO, socket or device)");
  CHECK_FALSE(read_regular_file("/dev/zero", kMaxTextFileBytes, why));  // would never end
  CHECK(why == "it is not a regular file (a FIFO, socket or device)");
  std::ofstream(dir / "big.yaml") << std::string(kMaxTextFileBytes + 1, '#');
  CHECK_FALSE(read_regular_file((dir / "big.yaml").string(), kMaxTextFileBytes, why));
  CHECK(why == "it is larger than the 1.0 MiB limit (1.0 MiB)");
  std::ofstream(dir / "ok.yaml") << "vrgraph: 1\n";
  CHECK(read_regular_file((dir / "ok.yaml").string(), kMaxTextFileBytes, why) == "vrgraph: 1\n");
  // Every reader goes through it: graphs and display profiles alike.
  Diagnostics d;
  graph::load_graph_file((dir / "fifo").string(), d);
  CHECK(d.format().find("fifo: error: cannot read file: it is not a regular file") != std::string::npos);
  const std::string text = compile_errors("vrgraph: 1\ndisplay: /dev/zero\npasses:\n"
                                          "  - {name: p, type: pattern, out: {dst: a}}\noutputs: [a]\n");
  CHECK(text == "/dev/zero: error: cannot read file: it is not a regular file (a FIFO, socket or device)\n");
}

TEST_CASE("an EXR header attribute that claims more bytes than the file holds is refused before it is allocated") {
  const fs::path dir = temp_dir("exr_header");
  const std::string path = (dir / "a.exr").string();
  io::write_exr(path, io::ImageF::filled(4, 4, 4, 0.5f));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t size_at = bytes.find(std::string("channels\0chlist\0", 16)) + 16;  // the int32 after the type
  REQUIRE(size_at > 16);
  for (const int32_t claimed : {int32_t(0x7ffffff0), int32_t(-2147483647 - 1)}) {
    std::string bad = bytes;
    for (int k = 0; k < 4; ++k) bad[size_at + size_t(k)] = char((uint32_t(claimed) >> (8 * k)) & 0xff);  // little-endian
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
    CHECK_THROWS_WITH(io::read_exr_rgba(path), "input '" + path + "': corrupt or truncated OpenEXR file (header attribute "
                                                   "'channels' claims " + std::to_string(claimed) +
                                                   " bytes, beyond the end of the file)");
  }
  // Cut inside an attribute's type name, and an attribute name without its end.
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, size_at - 3);
  CHECK_THROWS_WITH(io::read_exr_rgba(path), "input '" + path + "': corrupt or truncated OpenEXR file (a header is cut short)");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, 8) + std::string(300, 'x') + bytes.substr(8);
  CHECK_THROWS_WITH(io::read_exr_rgba(path), "input '" + path + "': corrupt or truncated OpenEXR file (a header attribute's "
                                                 "name is longer than 255 characters)");
}

TEST_CASE("a second YAML document is an error, in a graph file and in a --set value") {
  Diagnostics d;
  graph::parse_graph("vrgraph: 1\npasses: []\noutputs: []\n---\nvrgraph: 1\n", "g.yaml", d);
  CHECK(d.format() == "g.yaml:4:1: error: a second YAML document (after '---'); the file must hold one, the one "
                      "starting at line 1\n");
  // Text that starts no document at all: yaml-cpp's LoadAll would loop forever on it (jbeder/yaml-cpp#1040).
  Diagnostics stray;
  graph::parse_graph(", x", "g.yaml", stray);
  CHECK(stray.format() == "g.yaml:1:1: error: YAML syntax: unexpected ','\n");
  CHECK(compile_errors(kBlurGraph, {"b.sigma=1\n---\n2"}) ==
        "--set b.sigma=1\\x0a---\\x0a2: error: the value holds a second YAML document (after '---'); give one value\n");
}

TEST_CASE("one key set twice and one name declared twice are errors naming both places") {
  CHECK(compile_errors(kBlurGraph, {"b.sigma=1", "b.sigma=2"}) ==
        "--set b.sigma=2: error: 'b.sigma' is set twice: by --set b.sigma=1 and by --set b.sigma=2\n");
  CHECK(compile_errors(kBlurGraph, {"display.ipd_mm=60", "display.ipd_mm=70"}).find("'display.ipd_mm' is set twice") !=
        std::string::npos);
  Diagnostics d;
  graph::parse_graph("vrgraph: 1\ninputs: [a,\n  a]\nresources:\n  x: {}\n  x: {}\npasses: []\noutputs: []\n", "g.yaml", d);
  CHECK(d.format().find("g.yaml:3:3: error: input 'a' is declared twice (first at line 2)") != std::string::npos);
  CHECK(d.format().find("g.yaml:6:3: error: resource 'x' is declared twice (first at line 5)") != std::string::npos);
  CHECK(fake_errors("vrgraph: 1\npasses:\n  - {name: a, type: source, out: {dst: x}}\noutputs: [x,\n  x]\n")
            .find("test.yaml:5:3: error: output 'x' is listed twice (first at line 4, column 11)") != std::string::npos);
}

TEST_CASE("a profile that fails to load is reported once, not again by every pass that needs it") {
  const fs::path dir = temp_dir("profile");
  std::ofstream(dir / "broken.yaml") << "kind: desktop\nresolution: [1920]\n";
  const std::string text =
      compile_errors("vrgraph: 1\ndisplay: " + (dir / "broken.yaml").string() + "\ninputs: {c: rgba, z: z}\npasses:\n"
                     "  - {name: d, type: dof, in: {color: c, depth: z}, out: {dst: o}}\n"
                     "  - {name: f, type: foveate, in: {src: o}, out: {dst: f}}\n"
                     "resources: {s: {size: display}}\noutputs: [f]\n");
  INFO(text);
  CHECK(text.find("broken.yaml") != std::string::npos);
  CHECK(text.find("needs a display profile") == std::string::npos);
  // Without any profile the same passes do say what they need.
  CHECK(compile_errors("vrgraph: 1\ninputs: {c: rgba, z: z}\npasses:\n"
                       "  - {name: d, type: dof, in: {color: c, depth: z}, out: {dst: o}}\noutputs: [o]\n")
            .find("a dof pass needs a display profile") != std::string::npos);
}

TEST_CASE("every image size is checked where it is made, a size from the display profile included") {
  const std::string text = compile_errors("vrgraph: 1\nscene: {preset: single}\npasses:\n"
                                          "  - {name: r, type: raster, out: {color: c}}\noutputs: [c]\n",
                                          {"display.resolution=[20000, 100]"});
  CHECK(text.find("g.yaml:4:42: error: 'c' would be 20000x100 (from pass 'r'); each side of an image must be "
                  "1..16384 px") != std::string::npos);
}

TEST_CASE("check keeps its size column apart at the largest image size") {
  Diagnostics d;
  auto plan = graph::compile_graph_text("vrgraph: 1\npasses:\n  - {name: p, type: pattern, out: {dst: a}, params: "
                                        "{size: [16384, 16384]}}\noutputs: [a]\n", "g.yaml", {}, passes::builtin_registry(), d);
  REQUIRE(plan);
  const std::string text = graph::plan_text(*plan);
  CHECK(text.find("  a                 output     rgba16f  16384x16384  ") != std::string::npos);
}

TEST_CASE("numbers in messages are short, however large or small") {
  CHECK(compile_errors(kBlurGraph, {"b.sigma=1e300"}) ==
        "--set b.sigma=1e300: error: parameter 'sigma' of pass 'b' = 1e+300 is outside its range [0, 1000] px\n");
  CHECK(compile_errors(kBlurGraph, {"b.sigma=-1e-9"}).find("= -1e-09 is outside") != std::string::npos);
  Diagnostics d;
  graph::parse_graph("vrgraph: 1\nresources: {a: {size: {like: b, scale: 1e300}}}\npasses: []\noutputs: []\n", "g.yaml", d);
  CHECK(d.format() == "g.yaml:2:40: error: size scale must be in (0, 64], got 1e+300, 1e+300\n");
}

TEST_CASE("terminal controls and bytes that are not UTF-8 are escaped in messages and in JSON") {
  // ESC, a newline, the C1 CSI (U+009B, C2 9B), a lone continuation byte, an overlong '/' (C0 AF), a UTF-16
  // surrogate (ED A0 80) and a truncated sequence; "é" and "·" are valid UTF-8 and stay as they are.
  const std::string raw = "a\x1b[31m\nb\xc2\x9b\x80\xc0\xaf\xed\xa0\x80\xc3 \xc3\xa9\xc2\xb7";
  CHECK(printable(raw) == "a\\x1b[31m\\x0ab\\xc2\\x9b\\x80\\xc0\\xaf\\xed\\xa0\\x80\\xc3 \xc3\xa9\xc2\xb7");
  CHECK(printable_text("line 1\nline\x1b 2\n") == "line 1\nline\\x1b 2\n");
  CHECK(valid_utf8(raw) == "a\x1b[31m\nb\xc2\x9b\\x80\\xc0\\xaf\\xed\\xa0\\x80\\xc3 \xc3\xa9\xc2\xb7");
  // Every diagnostic goes through printable(), its file name included.
  Diagnostics d;
  d.error({"g\xff.yaml", 2, 3}, "name '\x1b]0;title\x07'");
  CHECK(d.format() == "g\\xff.yaml:2:3: error: name '\\x1b]0;title\\x07'\n");
  const nlohmann::json j = {{"graph", "g\xff.yaml"}, {"k\xfe", {"\x1b"}}};
  CHECK_THROWS(j.dump());  // what the tools did before: exit 1 over a file name
  CHECK(json_text(j, -1) == "{\"graph\":\"g\\\\xff.yaml\",\"k\\\\xfe\":[\"\\u001b\"]}");
}

TEST_CASE("out of memory says what could not be allocated") {
  CHECK_THROWS_WITH(with_memory_context("reading back output 'o' (8x8 rgba16f, 512 B)", []() -> int { throw std::bad_alloc(); }),
                    "out of memory reading back output 'o' (8x8 rgba16f, 512 B)");
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer reserves terabytes of address space and aborts on a failed allocation
  // In a child with 1 GiB of address space, a 16384x16384 RGBA image (4 GiB of floats) cannot be allocated.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const rlimit limit{rlim_t(1) << 30, rlim_t(1) << 30};
    ::setrlimit(RLIMIT_AS, &limit);
    try {
      io::ImageF::filled(16384, 16384, 4);
    } catch (const RuntimeFailure& e) {
      _exit(std::string(e.what()) == "out of memory for a 16384x16384 image of 4 float channels (4096.0 MiB)" ? 0 : 3);
    } catch (...) {
      _exit(4);
    }
    _exit(5);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
#endif
}

TEST_CASE("a Gaussian tends to the identity as sigma tends to 0, with no NaN on the way") {
  for (double sigma : {0.0, 5e-324, 1e-300, 1e-160, 1e-20}) {
    INFO(sigma);
    CHECK(optics::gaussian_half_kernel(sigma, 3) == std::vector<double>{1, 0, 0, 0});
  }
  const std::vector<double> w = optics::gaussian_half_kernel(0.25, 1);  // e^-8 / (1 + 2 e^-8) at d = 1
  CHECK(w[1] == Approx(std::exp(-8.0) / (1 + 2 * std::exp(-8.0))).epsilon(1e-12));
}
