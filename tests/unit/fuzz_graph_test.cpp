// Fuzzing the graph loader and compiler (docs/reliability.md): random and mutated graph text, and random --set
// values, through load, overrides, profile and scene, and compile. Whatever the text, the result is a plan without
// errors or errors without a plan, every diagnostic is printable (no raw control byte reaches a terminal), and
// nothing else leaves: no other exception, and under the asan preset no memory error, leak or undefined behaviour.
// VRGRAPH_FUZZ_CASES sets the number of cases (tests/support/fuzz.hpp).
#include <catch2/catch.hpp>

#include <filesystem>

#include "../support/fuzz.hpp"
#include "core/json_text.hpp"
#include "core/read_file.hpp"
#include "graph/context.hpp"
#include "graph/report.hpp"
#include "passes/builtin.hpp"

using namespace vrg;
namespace fuzz = vrg::test::fuzz;

namespace {

std::vector<std::string> corpus() {
  std::vector<std::string> graphs;
  for (const auto& e : std::filesystem::directory_iterator(std::string(VRGRAPH_SOURCE_DIR) + "/configs/graphs")) {
    std::string why;
    if (auto text = read_regular_file(e.path().string(), kMaxTextFileBytes, why)) graphs.push_back(*text);
  }
  std::sort(graphs.begin(), graphs.end());  // directory order is not stable; the cases must be
  // What the shipped graphs do not use: inputs with channels and sizes, relative sizes, declared formats.
  graphs.push_back("vrgraph: 1\ndisplay: guenter_1080p_590mm\ninputs: {frame: {channels: rgba, size: [64, 32]}, z: z}\n"
                   "resources:\n  half: {format: rgba32f, size: {like: frame, scale: [0.5, 0.25]}}\n"
                   "  big: {size: display}\npasses:\n"
                   "  - {name: d, type: dof, in: {color: frame, depth: z}, out: {dst: sharp}, params: {focus_mm: 600}}\n"
                   "  - {name: h, type: gaussian, in: {src: sharp}, out: {dst: half}, params: {sigma: 0.5, radius: 2}}\n"
                   "  - {name: c, type: copy, in: {src: half}, out: {dst: big}}\noutputs: [half, big]\n");
  return graphs;
}

const char* const kExtremes[] = {"0", "-1", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "[]", "{}", "~", "''",
                                 "[0, 0]", "[-5, 3]", "[16385, 1]", "[1e9, 1e9]", "16384", "display", "{like: nowhere}",
                                 "{like: frame, scale: 64}", "*a", "&a x", "!!binary AAAA", "[[[[[[[[]]]]]]]]", "\"\\e[31m\"",
                                 "\"\\xff\"", "a.b", "a:b", "\"\"", "99999999999999999999", "0x10", "true", "[1, [2]]"};

const char* const kTokens[] = {"vrgraph", "passes", "outputs", "inputs", "resources", "display", "scene", "name",
                               "type", "in", "out", "params", "size", "like", "scale", "format", "channels", "src",
                               "dst", "color", "depth", "left", "right", "gaussian", "raster", "dof", "distort",
                               "foveate", "foveated_raster", "pattern", "copy", "convert", "anaglyph", "sigma",
                               "radius", "m", "gaze", "rgba16f", "r32f", "d32", "z", "rgba", "preset", "ee267",
                               "rift_cv1", ":", ": ", ", ", "{", "}", "[", "]", "- ", "\n", "\n  ", "\n    ", "---",
                               "&x ", "*x", "!!str ", "#", "'", "\"", "1", "-3", "0.5", "1e9", "|", ">"};

// Line-level edits of a graph: drop, duplicate or swap lines, put an extreme value after a key, splice in a line of
// another graph.
std::string mutate_lines(const std::string& text, const std::vector<std::string>& all, std::mt19937_64& rng) {
  auto lines_of = [](const std::string& t) {
    std::vector<std::string> out;
    size_t start = 0;
    for (size_t nl; (nl = t.find('\n', start)) != std::string::npos; start = nl + 1) out.push_back(t.substr(start, nl - start));
    if (start < t.size()) out.push_back(t.substr(start));
    return out;
  };
  std::vector<std::string> lines = lines_of(text);
  const int edits = 1 + int(fuzz::below(rng, 4));
  for (int e = 0; e < edits && !lines.empty(); ++e) {
    const size_t i = fuzz::below(rng, lines.size());
    switch (fuzz::below(rng, 5)) {
      case 0: lines.erase(lines.begin() + long(i)); break;
      case 1: lines.insert(lines.begin() + long(i), lines[i]); break;
      case 2: std::swap(lines[i], lines[fuzz::below(rng, lines.size())]); break;
      case 3: {
        const size_t colon = lines[i].rfind(": ");
        const std::string v = kExtremes[fuzz::below(rng, std::size(kExtremes))];
        if (colon != std::string::npos) lines[i] = lines[i].substr(0, colon + 2) + v;
        break;
      }
      case 4: {
        const std::vector<std::string> other = lines_of(all[fuzz::below(rng, all.size())]);
        if (!other.empty()) lines.insert(lines.begin() + long(i), other[fuzz::below(rng, other.size())]);
        break;
      }
    }
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::string token_soup(std::mt19937_64& rng) {
  std::string s = fuzz::below(rng, 2) ? "vrgraph: 1\n" : "";
  const size_t n = 1 + fuzz::below(rng, 80);
  for (size_t i = 0; i < n; ++i) s += kTokens[fuzz::below(rng, std::size(kTokens))];
  return s;
}

// A well-formed graph of random passes wired at random among a few names, with random parameter values: the
// compiler's own stages (cycles, culling, shapes, aliasing, barriers) rather than the loader's.
std::string random_graph(std::mt19937_64& rng) {
  const graph::PassRegistry& reg = passes::builtin_registry();
  const std::vector<std::string> types = reg.type_names();
  const char* names[] = {"a", "b", "c", "d", "frame", "z"};
  std::string g = "vrgraph: 1\ndisplay: rift_cv1\nscene: {preset: single, tessellation: 1}\ninputs: {frame: rgba, z: z}\n"
                  "passes:\n";
  const size_t n = 1 + fuzz::below(rng, 6);
  for (size_t i = 0; i < n; ++i) {
    const graph::PassType* t = reg.find(types[fuzz::below(rng, types.size())]);
    g += "  - name: p" + std::to_string(i) + "\n    type: " + t->schema.type + "\n    in: {";
    for (const graph::SlotSpec& s : t->schema.inputs) g += s.name + ": " + names[fuzz::below(rng, 6)] + ", ";
    g += "}\n    out: {";
    for (const graph::SlotSpec& s : t->schema.outputs)
      if (fuzz::below(rng, 3)) g += s.name + ": " + names[fuzz::below(rng, 4)] + ", ";
    g += "}\n    params: {";
    for (const graph::ParamSpec& p : t->schema.params)
      if (fuzz::below(rng, 3) == 0) g += p.name + ": " + kExtremes[fuzz::below(rng, std::size(kExtremes))] + ", ";
    g += "}\n";
  }
  g += "outputs: [" + std::string(names[fuzz::below(rng, 4)]) + "]\n";
  return g;
}

std::vector<std::string> random_sets(std::mt19937_64& rng) {
  std::vector<std::string> sets;
  const char* targets[] = {"p0", "blur", "left", "display", "scene", "nowhere", ""};
  const char* keys[] = {"sigma", "size", "m", "gaze", "resolution", "ipd_mm", "spin", "x", ""};
  for (size_t i = fuzz::below(rng, 4); i-- > 0;)
    sets.push_back(std::string(targets[fuzz::below(rng, std::size(targets))]) + "." +
                   keys[fuzz::below(rng, std::size(keys))] + "=" + kExtremes[fuzz::below(rng, std::size(kExtremes))]);
  return sets;
}

}  // namespace

TEST_CASE("fuzz: random and mutated graphs compile or report errors and nothing else") {
  const std::vector<std::string> graphs = corpus();
  const size_t first = fuzz::first_case(), count = fuzz::case_count(2000);
  size_t compiled = 0, rejected = 0;
  for (size_t i = first; i < first + count; ++i) {
    std::mt19937_64 rng = fuzz::case_rng(14, i);
    std::string text;
    switch (i % 4) {
      case 0: text = fuzz::mutate_bytes(graphs[fuzz::below(rng, graphs.size())], rng); break;
      case 1: text = mutate_lines(graphs[fuzz::below(rng, graphs.size())], graphs, rng); break;
      case 2: text = token_soup(rng); break;
      case 3: text = random_graph(rng); break;
    }
    const std::vector<std::string> sets = fuzz::below(rng, 3) == 0 ? random_sets(rng) : std::vector<std::string>{};
    if (fuzz::show_cases()) std::fprintf(stderr, "case %zu:\n%s\n--set %s\n", i, text.c_str(), sets.empty() ? "" : sets[0].c_str());
    Diagnostics d;
    try {
      const auto plan = graph::compile_graph_text(text, "fuzz.yaml", sets, passes::builtin_registry(), d);
      if (plan) {
        ++compiled;
        const std::string report = graph::plan_text(*plan) + json_text(graph::plan_json(*plan));
        if (d.has_errors() || report.empty()) FAIL("case " << i << ": a plan with errors:\n" << d.format());
      } else {
        ++rejected;
        if (!d.has_errors()) FAIL("case " << i << ": no plan and no error:\n" << text);
      }
      if (!fuzz::printable_report(d.format())) FAIL("case " << i << ": a diagnostic with a raw control byte");
    } catch (const InputError& e) {  // as the tools report it: exit status 2 with the message
      ++rejected;
      if (!fuzz::printable_report(e.diagnostics().format())) FAIL("case " << i << ": a diagnostic with a raw control byte");
    } catch (const std::exception& e) {
      FAIL("case " << i << " threw " << e.what() << ":\n" << text);
    }
  }
  INFO(compiled << " compiled, " << rejected << " rejected");
  CHECK(compiled + rejected == count);
  CHECK((count < 100 || (compiled > 0 && rejected > 0)));
}
