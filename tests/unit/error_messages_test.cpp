// One graph per compiler and loader error message not pinned elsewhere: each must be reported, at its line.
#include <catch2/catch.hpp>

#include "fake_passes.hpp"
#include "graph/loader.hpp"

using namespace vrg;

namespace {

struct Case {
  const char* yaml;
  const char* message;
  int line;
};

// Each YAML starts after "vrgraph: 1\n", so its first line is line 2.
const Case kCases[] = {
    {"inputs: [a, a]\npasses: []\noutputs: []\n", "input 'a' is declared twice", 2},
    {"inputs: 5\npasses: []\noutputs: []\n", "'inputs' must be a list of names or a mapping", 2},
    {"inputs: [[x]]\npasses: []\noutputs: []\n", "each entry of 'inputs' must be a name", 2},
    {"resources: [a]\npasses: []\noutputs: []\n", "'resources' must be a mapping NAME: {format, size}", 2},
    {"resources: {a: 3}\npasses: []\noutputs: []\n", "resource 'a' must be a mapping {format, size}", 2},
    {"resources: {a: {format: rgba8}, a: {}}\npasses: []\noutputs: []\n", "resource 'a' is declared twice", 2},
    {"resources: {a: {colour: rgba8}}\npasses: []\noutputs: []\n", "unknown key 'colour' in resource 'a'", 2},
    {"resources: {a: {size: {scale: 2}}}\npasses: []\noutputs: []\n", "a relative size needs 'like: RESOURCE'", 2},
    {"resources: {a: {size: [1, 2, 3]}}\npasses: []\noutputs: []\n", "size must be [width, height]", 2},
    {"resources: {a: {size: [20000, 2]}}\npasses: []\noutputs: []\n", "size width 20000 is outside 1..16384 px", 2},
    {"passes: {a: 1}\noutputs: []\n", "'passes' must be a list of passes", 2},
    {"passes: [3]\noutputs: []\n", "each pass must be a mapping {name, type, in, out, params}", 2},
    {"passes:\n  - {name: a, type: filter, in: {src: x, src: y}}\noutputs: []\n", "slot 'src' is bound twice in pass 'a'", 3},
    {"passes:\n  - {name: a, type: source, params: [1]}\noutputs: []\n", "'params' of pass 'a' must be a mapping", 3},
    {"passes:\n  - {name: a, type: source, params: {gain: 1, gain: 2}}\noutputs: []\n", "parameter 'gain' is given twice", 3},
    {"passes:\n  - {name: [x], type: source}\noutputs: []\n", "pass name must be a name", 3},
    {"passes: []\noutputs: x\n", "'outputs' must be a list of resource names", 3},
    {"passes:\n  - {name: a, type: source, out: {dst: x}}\noutputs: [x, x]\n", "output 'x' is listed twice", 4},
    {"resources: {ghost: {}}\npasses:\n  - {name: a, type: source, out: {dst: x}}\noutputs: [x]\n",
     "resource 'ghost' is declared but no pass writes it", 2},
    {"inputs: [f]\nresources: {f: {}}\npasses:\n  - {name: a, type: filter, in: {src: f}, out: {dst: x}}\noutputs: [x]\n",
     "resource 'f' is a graph input; declare its format and size under 'inputs'", 3},
    {"passes:\n  - {name: a, type: source, in: {dst: x}}\noutputs: []\n",
     "has no input slot 'dst' ('dst' is an output: put it under 'out')", 3},
    {"inputs: [f]\npasses:\n  - {name: a, type: filter, out: {src: f}}\noutputs: []\n",
     "has no output slot 'src' ('src' is an input: put it under 'in')", 4},
    {"passes:\n  - {name: a, type: filter, out: {dts: x}}\noutputs: []\n", "has no output slot 'dts' (did you mean 'dst'?)", 3},
    {"passes:\n  - {name: a, type: source, out: {dst: x}, params: {size: 4}}\noutputs: [x]\n",
     "parameter 'size' of pass 'a' must be a pair [w, h], got a scalar", 3},
    {"passes:\n  - {name: a, type: source, out: {dst: x}, params: {gain: 11}}\noutputs: [x]\n",
     "parameter 'gain' of pass 'a' = 11 is outside its range [0, 10]", 3},
    {"resources: {h: {size: {like: nowhere}}}\npasses:\n  - {name: a, type: source, out: {dst: h}}\noutputs: [h]\n",
     "size of 'h' is 'like: nowhere', but 'nowhere' is not a resource shaped before it", 2},
    {"resources: {h: {size: {like: x, scale: 64}}}\npasses:\n  - {name: a, type: source, out: {dst: x}, params: {size: [1000, 10]}}\n"
     "  - {name: b, type: source, out: {dst: h}}\noutputs: [x, h]\n",
     "size of 'h' is 64000x640, above the 16384 px limit", 2},
    {"display: [1]\npasses: []\noutputs: []\n", "'display' (a profile name or path) must be a name", 2},
    {"vrgraph: 1\npasses: []\noutputs: []\n", "duplicate key 'vrgraph' in the graph", 2},
};

}  // namespace

TEST_CASE("every compiler and loader error message is reported at its line") {
  for (const Case& c : kCases) {
    Diagnostics d;
    test::compile_text(std::string("vrgraph: 1\n") + c.yaml, d);
    INFO("graph:\n" << c.yaml << "diagnostics:\n" << d.format());
    bool found = false;
    for (const Diagnostic& x : d.all())
      found = found || (x.severity == Severity::error && x.message.find(c.message) != std::string::npos &&
                        x.loc.line == c.line);
    CHECK(found);
  }
}

TEST_CASE("a graph that is not a mapping is reported") {
  Diagnostics d;
  graph::parse_graph("- just\n- a list\n", "list.yaml", d);
  REQUIRE(d.error_count() == 1);
  CHECK(format_diagnostic(d.all()[0]) ==
        "list.yaml:1:1: error: a graph must be a YAML mapping with keys vrgraph, passes and outputs, got a list");
}

#include "graph/context.hpp"
#include "passes/builtin.hpp"

TEST_CASE("every pass-level error message of the built-in passes is reported") {
  const struct {
    const char* yaml;
    const char* message;
  } cases[] = {
      {"passes:\n  - {name: a, type: foveated_raster, out: {dst: x}}\noutputs: [x]\n",
       "a foveated_raster pass needs a 'scene:' section"},
      {"inputs: [f]\npasses:\n  - {name: a, type: foveate, in: {src: f}, out: {dst: x}}\noutputs: [x]\n",
       "a foveate pass needs a display profile"},
      {"inputs: [c, {}]\npasses: []\noutputs: []\n", "each entry of 'inputs' must be a name"},
      {"inputs: {c: rgba, z: z}\npasses:\n  - {name: a, type: dof, in: {color: c, depth: z}, out: {dst: x}}\noutputs: [x]\n",
       "a dof pass needs a display profile"},
      {"display: guenter_1080p_590mm\ninputs: [f]\npasses:\n  - {name: a, type: foveate, in: {src: f}, out: {dst: x}, "
       "params: {layers: 3, s2: 2}}\noutputs: [x]\n",
       "give all of s2..s3 or none (optimised)"},
      {"inputs: {l: {format: rgba16f}, r: {format: rgba32f}}\npasses:\n  - {name: a, type: anaglyph, in: {left: l, "
       "right: r}, out: {dst: x}}\noutputs: [x]\n",
       "the left and right images must have one format, got rgba16f and rgba32f"},
      {"display: guenter_1080p_590mm\ninputs: [f]\npasses:\n  - {name: a, type: foveate, in: {src: f}, out: {dst: x}, "
       "params: {layers: 3, s2: 4, s3: 2}}\noutputs: [x]\n",
       "sampling factors must increase: s_3 = 2 after s_2 = 4"},
      {"scene: {preset: ee267, shading_cost: 5000}\npasses:\n  - {name: r, type: raster, out: {color: c}}\noutputs: [c]\n",
       "scene shading_cost must be 0..1024 octaves"},
      {"scene: {preset: ee267, backdrop: maybe}\npasses:\n  - {name: r, type: raster, out: {color: c}}\noutputs: [c]\n",
       "scene backdrop must be true or false"},
      {"display: rift_dk1\nscene: {preset: ee267}\npasses:\n  - {name: r, type: raster, out: {color: c}, "
       "params: {size: [64, 64], target: distortion}}\noutputs: [c]\n",
       "give either 'size' or 'target: distortion' (which sets the size), not both"},
      {"scene: {preset: ee267}\npasses:\n  - {name: r, type: raster, out: {color: c}, "
       "params: {deferred: on, depth_prepass: on}}\noutputs: [c]\n",
       "'deferred: on' and 'depth_prepass: on' both shade each pixel once; choose one"},
      {"display: guenter_1080p_590mm\nscene: {preset: ee267}\npasses:\n  - {name: r, type: foveated_raster, "
       "out: {dst: c}, params: {deferred: on, shading: gouraud}}\noutputs: [c]\n",
       "'deferred: on' needs per-pixel shading (phong or flat); gouraud shades at the vertices"},
      {"resources: {g: {size: [64, 64]}}\npasses:\n  - {name: g, type: pattern, out: {dst: g}}\n"
       "  - {name: d, type: distort, in: {left: g, right: g}, out: {dst: x}}\noutputs: [x]\n",
       "a distort pass needs a headset profile ('display:')"},
      {"display: rift_dk1\nresources: {g: {size: [640, 800]}}\npasses:\n  - {name: g, type: pattern, out: {dst: g}}\n"
       "  - {name: d, type: distort, in: {left: g, right: g}, out: {dst: x}, params: {target: distortion}}\n"
       "outputs: [x]\n",
       "with 'target: distortion' the eye images must be 2124x2976"},
  };
  for (const auto& c : cases) {
    Diagnostics d;
    graph::compile_graph_text(std::string("vrgraph: 1\n") + c.yaml, "p.yaml", {}, passes::builtin_registry(), d);
    INFO("graph:\n" << c.yaml << "diagnostics:\n" << d.format());
    bool found = false;
    for (const Diagnostic& x : d.all()) found = found || (x.severity == Severity::error && x.message.find(c.message) != std::string::npos);
    CHECK(found);
  }
}
