// Bad input never crashes the compiler: every shipped graph, mutated many ways (bytes flipped, lines dropped or
// duplicated, values replaced by extremes), either compiles or yields diagnostics; nothing else escapes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "graph/context.hpp"
#include "passes/builtin.hpp"

using namespace vrg;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string mutate(const std::string& text, std::mt19937& rng) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  static const char* values[] = {"0", "-1", "1e300", "nan", "inf", "[]", "{}", "[0, 0]", "[-5, 3]", "~", "\"\"",
                                 "[1e9, 1e9]", "16385", "display", "{like: nowhere}", "gaze", "-0.0", "[1]"};
  std::string out;
  const int kind = int(rng() % 4);
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string l = lines[i];
    const bool hit = rng() % std::max<size_t>(lines.size() / 2, 1) == 0;
    if (hit && kind == 0) continue;                             // drop a line
    if (hit && kind == 1) out += l + "\n";                      // duplicate it
    if (hit && kind == 2 && !l.empty()) l[rng() % l.size()] = char(32 + rng() % 95);  // flip a character
    if (hit && kind == 3) {                                     // replace a value with an extreme
      const size_t colon = l.rfind(": ");
      if (colon != std::string::npos) l = l.substr(0, colon + 2) + values[rng() % (sizeof values / sizeof *values)];
    }
    out += l + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("mutated graphs compile or report errors and never throw anything else") {
  std::mt19937 rng(12345);
  size_t compiled = 0, rejected = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(VRGRAPH_SOURCE_DIR) + "/configs/graphs")) {
    const std::string text = read(entry.path());
    for (int i = 0; i < 150; ++i) {
      const std::string g = mutate(text, rng);
      Diagnostics d;
      try {
        auto plan = graph::compile_graph_text(g, "mutated.yaml", {}, passes::builtin_registry(), d);
        (plan ? compiled : rejected)++;
        if (!plan) CHECK(d.has_errors());
      } catch (const InputError&) {
        ++rejected;
      } catch (const std::exception& e) {
        FAIL("graph " << entry.path().filename() << " mutated to:\n" << g << "\nthrew: " << e.what());
      }
    }
  }
  INFO(compiled << " mutated graphs compiled, " << rejected << " rejected with diagnostics");
  CHECK(rejected > 0);
  CHECK(compiled > 0);
}
