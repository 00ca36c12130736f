// Reading graph files: structure, keys and values, each problem at its line and column.
#include <catch2/catch.hpp>

#include "graph/loader.hpp"

using namespace vrg;
using namespace vrg::graph;

namespace {
std::string first_error(const std::string& yaml) {
  Diagnostics d;
  parse_graph(yaml, "g.yaml", d);
  for (const Diagnostic& x : d.all())
    if (x.severity == Severity::error) return format_diagnostic(x);
  return "";
}
}  // namespace

TEST_CASE("a YAML syntax error is reported at its line and column") {
  CHECK(first_error("vrgraph: 1\npasses: [\n") .find("g.yaml:3:1: error: YAML syntax:") == 0);
}

TEST_CASE("the schema version is required and checked") {
  CHECK(first_error("passes: []\noutputs: []\n") == "g.yaml:1:1: error: missing 'vrgraph: 1' (the schema version)");
  CHECK(first_error("vrgraph: 2\npasses: []\noutputs: []\n") ==
        "g.yaml:1:10: error: unsupported schema version 2; this vrgraph reads 1");
}

TEST_CASE("a graph without passes or outputs is reported") {
  CHECK(first_error("vrgraph: 1\noutputs: []\n") == "g.yaml:1:1: error: the graph has no 'passes'");
  CHECK(first_error("vrgraph: 1\npasses: []\n").find("the graph has no 'outputs'") != std::string::npos);
}

TEST_CASE("a duplicate key and a duplicate pass name are errors") {
  CHECK(first_error("vrgraph: 1\npasses: []\npasses: []\noutputs: []\n") ==
        "g.yaml:3:1: error: duplicate key 'passes' in the graph");
  CHECK(first_error("vrgraph: 1\npasses:\n  - {name: a, type: t}\n  - {name: a, type: t}\noutputs: []\n") ==
        "g.yaml:4:5: error: pass name 'a' is used twice (first at line 3)");
}

TEST_CASE("inputs are a list of names or a mapping to rgba or z") {
  Diagnostics d;
  GraphDesc g = parse_graph("vrgraph: 1\ninputs: {frame: rgba, zbuf: z, big: {channels: rgba, size: [640, 480]}}\n"
                            "passes: []\noutputs: []\n", "g.yaml", d);
  REQUIRE_FALSE(d.has_errors());
  REQUIRE(g.inputs.size() == 3);
  CHECK(g.inputs[1].channels == InputChannels::z);
  CHECK(g.inputs[2].size == Extent{640, 480});
  CHECK(first_error("vrgraph: 1\ninputs: {frame: rbga}\npasses: []\noutputs: []\n") ==
        "g.yaml:2:17: error: input 'frame' binds 'rgba' or 'z' channels, got 'rbga' (did you mean 'rgba'?)");
}

TEST_CASE("formats and sizes are checked where they are written") {
  CHECK(first_error("vrgraph: 1\nresources: {a: {format: rgba61f}}\npasses: []\noutputs: []\n") ==
        "g.yaml:2:25: error: unknown format 'rgba61f' for resource 'a' format (did you mean 'rgba16f'?); formats: "
        "rgba8, rgba16f, rgba32f, r32f, d32");
  CHECK(first_error("vrgraph: 1\nresources: {a: {size: [0, 10]}}\npasses: []\noutputs: []\n") ==
        "g.yaml:2:24: error: size width 0 is outside 1..16384 px");
  CHECK(first_error("vrgraph: 1\nresources: {a: {size: {like: b, scale: -1}}}\npasses: []\noutputs: []\n")
            .find("size scale must be in (0, 64]") != std::string::npos);
  CHECK(first_error("vrgraph: 1\nresources: {a: {size: big}}\npasses: []\noutputs: []\n")
            .find("size must be [width, height], 'display' or {like: RESOURCE, scale: S}") != std::string::npos);
}

TEST_CASE("a pass needs a name and a type and slots are mappings") {
  CHECK(first_error("vrgraph: 1\npasses:\n  - {type: t}\noutputs: []\n") == "g.yaml:3:5: error: pass has no 'name'");
  CHECK(first_error("vrgraph: 1\npasses:\n  - {name: a}\noutputs: []\n") == "g.yaml:3:5: error: pass 'a' has no 'type'");
  CHECK(first_error("vrgraph: 1\npasses:\n  - {name: a, type: t, in: [x]}\noutputs: []\n")
            .find("'in' of pass 'a' must be a mapping SLOT: RESOURCE") != std::string::npos);
}

TEST_CASE("a missing graph file is reported against its path") {
  Diagnostics d;
  load_graph_file("/nonexistent/graph.yaml", d);
  REQUIRE(d.error_count() == 1);
  CHECK(format_diagnostic(d.all()[0]) == "/nonexistent/graph.yaml: error: cannot read file: No such file or directory");
}
