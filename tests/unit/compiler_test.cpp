// The graph compiler without a GPU: culling, order, cycles, validation errors with locations, shapes, aliasing and
// barriers (fake pass registry, tests/unit/fake_passes.hpp).
#include <catch2/catch.hpp>

#include <algorithm>

#include "fake_passes.hpp"
#include "graph/loader.hpp"
#include "graph/overrides.hpp"
#include "graph/context.hpp"
#include "passes/builtin.hpp"

using namespace vrg;
using namespace vrg::graph;
using vrg::test::compile_text;

namespace {

bool has_error(const Diagnostics& d, const std::string& text, int line = 0, int col = 0) {
  UNSCOPED_INFO(d.format());
  for (const Diagnostic& x : d.all())
    if (x.severity == Severity::error && x.message.find(text) != std::string::npos && (line == 0 || x.loc.line == line) &&
        (col == 0 || x.loc.col == col))
      return true;
  return false;
}

std::vector<std::string> order_of(const Plan& p) {
  std::vector<std::string> out;
  for (const PlannedPass& x : p.passes) out.push_back(x.name);
  return out;
}

const std::string kHeader = "vrgraph: 1\n";

}  // namespace

TEST_CASE("culls a pass whose output nobody reads and says why") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: src, type: source, out: {dst: a}}
  - {name: used, type: filter, in: {src: a}, out: {dst: b}}
  - {name: unused, type: filter, in: {src: a}, out: {dst: c}}
outputs: [b]
)", d);
  REQUIRE(plan);
  CHECK(order_of(*plan) == std::vector<std::string>{"src", "used"});
  REQUIRE(plan->culled.size() == 1);
  CHECK(plan->culled[0].name == "unused");
  CHECK(plan->culled[0].loc.line == 5);
  CHECK(plan->culled[0].reason.find("nothing reads what it writes ('c')") != std::string::npos);
}

TEST_CASE("culls a chain that feeds only culled passes") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: src, type: source, out: {dst: a}}
  - {name: keep, type: filter, in: {src: a}, out: {dst: out}}
  - {name: dead1, type: filter, in: {src: a}, out: {dst: x}}
  - {name: dead2, type: filter, in: {src: x}, out: {dst: y}}
outputs: [out]
)", d);
  REQUIRE(plan);
  REQUIRE(plan->culled.size() == 2);
  CHECK(plan->culled[0].name == "dead1");
  CHECK(plan->culled[0].reason.find("feeds only culled passes ('dead2')") != std::string::npos);
  CHECK(plan->find_resource("x") < 0);  // culled images are never allocated
}

TEST_CASE("keeps a pass that runs for its side effect and what feeds it") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: src, type: source, out: {dst: a}}
  - {name: out, type: filter, in: {src: a}, out: {dst: b}}
  - {name: feed, type: filter, in: {src: a}, out: {dst: c}}
  - {name: readback, type: probe, in: {src: c}}
outputs: [b]
)", d);
  REQUIRE(plan);
  CHECK(plan->culled.empty());
  CHECK(order_of(*plan) == std::vector<std::string>{"src", "out", "feed", "readback"});
}

TEST_CASE("orders producers first and keeps file order between independent passes") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: late, type: filter, in: {src: mid}, out: {dst: end}}
  - {name: other, type: source, out: {dst: o}}
  - {name: middle, type: filter, in: {src: start}, out: {dst: mid}}
  - {name: first, type: source, out: {dst: start}}
outputs: [end, o]
)", d);
  REQUIRE(plan);
  CHECK(order_of(*plan) == std::vector<std::string>{"other", "first", "middle", "late"});
}

TEST_CASE("reports a cycle with its path") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: a, type: filter, in: {src: z}, out: {dst: x}}
  - {name: b, type: filter, in: {src: x}, out: {dst: y}}
  - {name: c, type: filter, in: {src: y}, out: {dst: z}}
outputs: [y]
)", d);
  CHECK_FALSE(plan);
  REQUIRE(d.error_count() == 1);
  const std::string m = d.all()[0].message;
  CHECK(m.find("cycle in the graph: ") == 0);
  // Every pass of the cycle appears, in data-flow order, and the path closes on itself.
  CHECK((m.find("a -> b -> c -> a") != std::string::npos || m.find("b -> c -> a -> b") != std::string::npos ||
         m.find("c -> a -> b -> c") != std::string::npos));
}

TEST_CASE("reports a missing input with its location and a did-you-mean") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: src, type: source, out: {dst: image}}
  - {name: f, type: filter, in: {src: imag}, out: {dst: b}}
outputs: [b]
)", d);
  CHECK_FALSE(plan);
  CHECK(has_error(d, "pass 'f' reads 'imag', which no pass writes and which is not a graph input (did you mean 'image'?)",
                  4, 39));
}

TEST_CASE("reports two producers of one resource") {
  Diagnostics d;
  compile_text(kHeader + R"(passes:
  - {name: one, type: source, out: {dst: a}}
  - {name: two, type: source, out: {dst: a}}
outputs: [a]
)", d);
  CHECK(has_error(d, "resource 'a' has two producers: pass 'one' (line 3) and pass 'two'", 4));
}

TEST_CASE("reports a pass writing a graph input") {
  Diagnostics d;
  compile_text(kHeader + "inputs: [frame]\npasses:\n  - {name: s, type: source, out: {dst: frame}}\noutputs: [frame]\n", d);
  CHECK(has_error(d, "writes 'frame', which is a graph input", 4));
}

TEST_CASE("reports a format mismatch between a depth output and a color slot") {
  Diagnostics d;
  compile_text(kHeader + R"(passes:
  - {name: r, type: raster, out: {color: c, depth: z}}
  - {name: f, type: filter, in: {src: z}, out: {dst: out}}
outputs: [out]
)", d);
  CHECK(has_error(d, "format mismatch: slot 'src' of pass 'f' accepts rgba8|rgba16f|rgba32f|r32f, but 'z' is d32", 4));
}

TEST_CASE("reports a declared format the pass cannot write") {
  Diagnostics d;
  compile_text(kHeader + R"(resources:
  c: {format: rgba8}
passes:
  - {name: r, type: raster, out: {color: c}}
outputs: [c]
)", d);
  CHECK(has_error(d, "format mismatch: 'c' is declared rgba8, but pass 'r' writes it as rgba16f", 3));
}

TEST_CASE("reports inputs of different sizes where a pass needs them equal") {
  Diagnostics d;
  compile_text(kHeader + R"(passes:
  - {name: s1, type: source, out: {dst: a}, params: {size: [64, 32]}}
  - {name: s2, type: source, out: {dst: b}, params: {size: [32, 32]}}
  - {name: m, type: mix, in: {a: a, b: b}, out: {dst: out}}
outputs: [out]
)", d);
  CHECK(has_error(d, "size mismatch: slot 'b' of pass 'm' gets 'b' at 32x32, but slot 'a' gets 'a' at 64x32", 5));
}

TEST_CASE("reports a declared size that contradicts the pass") {
  Diagnostics d;
  compile_text(kHeader + R"(resources:
  b: {size: [10, 10]}
passes:
  - {name: s, type: source, out: {dst: a}}
  - {name: f, type: filter, in: {src: a}, out: {dst: b}}
outputs: [b]
)", d);
  CHECK(has_error(d, "size mismatch: 'b' is declared 10x10 (10x10), but pass 'f' writes it at 64x32", 3));
}

TEST_CASE("sizes relative to another resource and display sizes") {
  Diagnostics d;
  CompileOptions opt;
  opt.display = Extent{1280, 800};
  auto plan = compile_text(kHeader + R"(resources:
  half: {size: {like: full, scale: 0.5}}
  wide: {size: {like: full, scale: [2, 1]}}
  full: {size: display}
passes:
  - {name: a, type: source, out: {dst: full}}
  - {name: b, type: source, out: {dst: half}}
  - {name: c, type: source, out: {dst: wide}}
outputs: [full, half, wide]
)", d, opt);
  INFO(d.format());
  REQUIRE(plan);
  CHECK(plan->resources[size_t(plan->find_resource("full"))].size == Extent{1280, 800});
  CHECK(plan->resources[size_t(plan->find_resource("half"))].size == Extent{640, 400});
  CHECK(plan->resources[size_t(plan->find_resource("wide"))].size == Extent{2560, 800});
  Diagnostics d2;
  compile_text(kHeader + "resources: {a: {size: display}}\npasses:\n  - {name: s, type: source, out: {dst: a}}\noutputs: [a]\n", d2);
  CHECK(has_error(d2, "size 'display' of 'a' needs a display profile", 2));
}

TEST_CASE("an unknown key is an error with a did-you-mean") {
  Diagnostics d;
  compile_text(kHeader + "pases: []\npasses:\n  - {name: s, type: source, out: {dst: a}, parms: {}}\noutputs: [a]\n", d);
  CHECK(has_error(d, "unknown key 'pases' in the graph (did you mean 'passes'?)", 2, 1));
  CHECK(has_error(d, "unknown key 'parms' in a pass (did you mean 'params'?)", 4, 44));
}

TEST_CASE("misspelled pass types slots and parameters get a did-you-mean") {
  Diagnostics d;
  const GraphDesc g = parse_graph(kHeader + R"(inputs: [frame]
passes:
  - {name: a, type: gausian, in: {src: frame}, out: {dst: x}}
  - {name: b, type: gaussian, in: {scr: frame}, out: {dst: y}}
  - {name: c, type: gaussian, in: {src: frame}, out: {dst: z}, params: {sigam: 2}}
outputs: [x, y, z]
)", "t.yaml", d);
  compile_graph(g, passes::builtin_registry(), {}, d);
  CHECK(has_error(d, "unknown pass type 'gausian' (did you mean 'gaussian'?)", 4, 21));
  CHECK(has_error(d, "has no input slot 'scr' (did you mean 'src'?)", 5, 36));
  CHECK(has_error(d, "has no parameter 'sigam' (did you mean 'sigma'?)", 6, 73));
  CHECK(has_error(d, "needs its input slot 'src' connected", 5));
}

TEST_CASE("reports five mistakes at once each at its line and column") {
  Diagnostics d;
  const GraphDesc g = parse_graph(R"(vrgraph: 1
inputs: [frame]
passes:
  - {name: a, type: gaussian, in: {src: frame}, out: {dst: x}, params: {sigma: -1}}
  - {name: b, type: pattern, out: {dst: y}, params: {kind: chekerboard}}
  - {name: c, type: convert, in: {src: nothing}, out: {dst: z}}
  - {name: d, type: gaussian, in: {src: frame}, out: {dst: w}, params: {radius: 2.5}}
outputs: [x, y, z, w, v]
)", "five.yaml", d);
  compile_graph(g, passes::builtin_registry(), {}, d);
  CHECK(d.error_count() == 5);
  CHECK(has_error(d, "parameter 'sigma' of pass 'a' = -1 is outside its range [0, 1000] px", 4, 80));
  CHECK(has_error(d, "has no choice 'chekerboard' (did you mean 'checkerboard'?)", 5, 60));
  CHECK(has_error(d, "pass 'c' reads 'nothing'", 6, 40));
  CHECK(has_error(d, "parameter 'radius' of pass 'd' must be a whole number, got '2.5'", 7, 81));
  CHECK(has_error(d, "output 'v' is not written by any pass", 8, 23));
}

TEST_CASE("a chain of 6 blurs needs 2 transient memory blocks and the plan says so") {
  std::string yaml = kHeader + "passes:\n  - {name: p, type: pattern, out: {dst: b0}, params: {size: [256, 128]}}\n";
  for (int i = 1; i <= 6; ++i)
    yaml += "  - {name: blur" + std::to_string(i) + ", type: gaussian, in: {src: b" + std::to_string(i - 1) +
            "}, out: {dst: b" + std::to_string(i) + "}}\n";
  yaml += "outputs: [b6]\n";
  Diagnostics d;
  const GraphDesc g = parse_graph(yaml, "chain.yaml", d);
  auto plan = compile_graph(g, passes::builtin_registry(), {}, d);
  REQUIRE(plan);
  // b0..b5 (rgba16f) and six float scratch images are transient; with step lifetimes two blocks hold them all.
  int transient = 0;
  for (const PlannedResource& r : plan->resources) transient += r.block >= 0;
  CHECK(transient == 12);
  CHECK(plan->blocks.size() == 2);
  const uint64_t px = 256 * 128;
  CHECK(plan->transient_bytes_unaliased == 6 * px * 8 + 6 * px * 16);
  CHECK(plan->transient_bytes_aliased == px * 16 + px * 8);  // one float scratch block, one rgba16f block
  // No two images of one block are alive in the same step.
  for (const MemoryBlock& b : plan->blocks)
    for (int x : b.resources)
      for (int y : b.resources)
        if (x != y) {
          const PlannedResource &rx = plan->resources[size_t(x)], &ry = plan->resources[size_t(y)];
          CHECK((rx.last_step < ry.first_step || ry.last_step < rx.first_step));
        }
}

TEST_CASE("plans the barriers of a raster compute compute chain") {
  Diagnostics d;
  auto plan = compile_text(kHeader + R"(passes:
  - {name: draw, type: raster, out: {color: color}}
  - {name: shade, type: sampler, in: {src: color}, out: {dst: lit}}
  - {name: post, type: filter, in: {src: lit}, out: {dst: final}}
outputs: [final]
)", d);
  REQUIRE(plan);
  REQUIRE(plan->steps.size() == 3);
  const auto& draw = plan->steps[0].barriers;
  REQUIRE(draw.size() == 2);  // color and the pass-private depth buffer, both discarded
  for (const Barrier& b : draw) CHECK(b.old_layout == Layout::undefined);
  CHECK(plan->resources[size_t(draw[1].resource)].name == "draw.depth");
  CHECK(draw[1].new_layout == Layout::depth_attachment);
  CHECK(draw[1].dst_stages == stage_depth_tests);

  const int color = plan->find_resource("color");
  const auto& shade = plan->steps[1].barriers;
  REQUIRE(shade.size() == 2);
  const Barrier& c = *std::find_if(shade.begin(), shade.end(), [&](const Barrier& b) { return b.resource == color; });
  CHECK(c.old_layout == Layout::color_attachment);
  CHECK(c.new_layout == Layout::shader_read_only);
  CHECK(c.src_stages == stage_color_output);
  CHECK(c.src_access == access_color_write);
  CHECK(c.dst_stages == (stage_compute | stage_fragment));
  CHECK(c.dst_access == access_sampled_read);

  const int lit = plan->find_resource("lit");
  const auto& post = plan->steps[2].barriers;
  const Barrier& l = *std::find_if(post.begin(), post.end(), [&](const Barrier& b) { return b.resource == lit; });
  CHECK(l.old_layout == Layout::general);
  CHECK(l.new_layout == Layout::general);
  CHECK(l.src_access == access_storage_write);
  CHECK(l.dst_access == access_storage_read);

  REQUIRE(plan->readback_barriers.size() == 1);
  CHECK(plan->readback_barriers[0].new_layout == Layout::transfer_src);
  CHECK(plan->readback_barriers[0].src_access == access_storage_write);
}

TEST_CASE("an input is uploaded once and read in its steady state every frame") {
  Diagnostics d;
  auto plan = compile_text(kHeader + "inputs: [frame]\npasses:\n  - {name: f, type: filter, in: {src: frame}, out: {dst: o}}\noutputs: [o]\n", d);
  REQUIRE(plan);
  REQUIRE(plan->setup_barriers.size() == 1);
  CHECK(plan->setup_barriers[0].old_layout == Layout::transfer_dst);
  CHECK(plan->setup_barriers[0].new_layout == Layout::general);
  CHECK(plan->setup_barriers[0].src_access == access_transfer_write);
  // In the frame the input is already visible to the compute read: no barrier for it.
  for (const Barrier& b : plan->steps[0].barriers) CHECK(plan->resources[size_t(b.resource)].name != "frame");
}

TEST_CASE("a --set override replaces a parameter and a wrong target gets a did-you-mean") {
  Diagnostics d;
  GraphDesc g = parse_graph(kHeader + "passes:\n  - {name: src, type: source, out: {dst: a}, params: {gain: 2}}\noutputs: [a]\n",
                            "s.yaml", d);
  apply_overrides(g, {"src.gain=5.5", "sr.gain=1", "src.gain"}, d);
  CHECK(has_error(d, "the graph has no pass named 'sr' (did you mean 'src'?)"));
  CHECK(has_error(d, "expected --set PASS.PARAM=VALUE"));
  auto plan = compile_graph(g, test::fake_registry(), {}, d);
  REQUIRE(plan);
  CHECK(plan->passes[0].params.number("gain") == 5.5);
  Diagnostics d2;
  apply_overrides(g, {"src.gain=abc"}, d2);
  compile_graph(g, test::fake_registry(), {}, d2);
  REQUIRE(d2.error_count() == 1);
  CHECK(format_diagnostic(d2.all()[0]) ==
        "--set src.gain=abc: error: parameter 'gain' of pass 'src' must be a finite number, got 'abc'");
}

// One dof pass on a 1920x1080 input, compiled with the built-in passes.
std::optional<Plan> compile_dof_plan() {
  Diagnostics d;
  graph::GraphDesc g = parse_graph(kHeader + "display: guenter_1080p_590mm\ninputs: {c: rgba, z: z}\npasses:\n"
                                   "  - {name: d, type: dof, in: {color: c, depth: z}, out: {dst: o}}\noutputs: [o]\n",
                                   "dof.yaml", d);
  CompileOptions opt = graph_context(g, passes::builtin_registry(), default_config_dirs(), d);
  auto plan = compile_graph(g, passes::builtin_registry(), opt, d);
  INFO(d.format());
  REQUIRE(plan);
  return plan;
}

TEST_CASE("a history image keeps its memory and content from one frame to the next") {
  // The dof pass keeps its focus in a 1x1 history: never aliased, never discarded, made GENERAL once at setup.
  const auto plan = compile_dof_plan();
  const int h = plan->find_resource("d.focus");
  REQUIRE(h >= 0);
  CHECK(plan->resources[size_t(h)].kind == ResourceKind::history);
  CHECK(plan->resources[size_t(h)].block == -1);
  bool setup = false;
  for (const Barrier& b : plan->setup_barriers)
    setup = setup || (b.resource == h && b.old_layout == Layout::undefined && b.new_layout == Layout::general);
  CHECK(setup);
  for (const PlannedStep& s : plan->steps)
    for (const Barrier& b : s.barriers)
      if (b.resource == h) CHECK(b.old_layout == Layout::general);  // its content is kept
}

TEST_CASE("dof copies the sharp color by transfer, with the layouts a transfer needs and back") {
  // rgba16f in, rgba16f out: the copy step is vkCmdCopyImage (TRANSFER_SRC / TRANSFER_DST), and the gathers that
  // follow get the images back in GENERAL.
  const auto plan = compile_dof_plan();
  const int c = plan->find_resource("c"), o = plan->find_resource("o");
  REQUIRE(c >= 0);
  REQUIRE(o >= 0);
  const PlannedStep* copy = nullptr;
  const PlannedStep* gather = nullptr;
  for (const PlannedStep& s : plan->steps) {
    if (s.name == "copy") copy = &s;
    if (s.name == "gather") gather = &s;
  }
  REQUIRE(copy);
  REQUIRE(gather);
  auto use_of = [](const PlannedStep& s, int r) {
    for (const StepResourceUse& u : s.uses)
      if (u.resource == r) return u.use;
    FAIL("no use");
    return Use::storage_read;
  };
  CHECK(use_of(*copy, c) == Use::transfer_read);
  CHECK(use_of(*copy, o) == Use::transfer_write);
  auto layout_before = [&](const PlannedStep& s, int r, Layout want) {
    for (const Barrier& b : s.barriers)
      if (b.resource == r && b.new_layout == want) return true;
    return false;
  };
  CHECK(layout_before(*copy, c, Layout::transfer_src));
  CHECK(layout_before(*copy, o, Layout::transfer_dst));
  CHECK(layout_before(*gather, o, Layout::general));
}

TEST_CASE("a tile list buffer is written, appended to and read as dispatch arguments behind buffer barriers") {
  // dof: reduce empties the lists (write), dilate appends (atomics), distances and gather are dispatched from them
  // (indirect).
  const auto plan = compile_dof_plan();
  const int list = plan->find_resource("d.tile_list");
  REQUIRE(list >= 0);
  const PlannedResource& r = plan->resources[size_t(list)];
  CHECK(r.buffer);
  CHECK(r.block == -1);
  // Three lists: the tiles to gather over the disc, those whose distances the gathers read, those for the spiral.
  CHECK(r.bytes == 3 * (16 + 4 * uint64_t((1920 + 15) / 16) * ((1080 + 15) / 16)));
  auto barrier_on = [&](const std::string& step) -> const Barrier* {
    for (const PlannedStep& s : plan->steps)
      if (s.name == step)
        for (const Barrier& b : s.barriers)
          if (b.resource == list) return &b;
    return nullptr;
  };
  // The append waits for the reset; the dispatch waits for the append, at the indirect stage and in the shader.
  const Barrier* append = barrier_on("dilate");
  REQUIRE(append);
  CHECK(append->src_access == access_storage_write);
  CHECK(append->dst_access == (access_storage_read | access_storage_write));
  // The first dispatch from it waits; the second reads after a read and needs nothing more.
  CHECK(!barrier_on("gather"));
  const Barrier* dispatch = barrier_on("distances");
  REQUIRE(dispatch);
  CHECK(dispatch->src_stages == stage_compute);
  CHECK(dispatch->src_access == access_storage_write);
  CHECK(dispatch->dst_stages == (stage_indirect | stage_compute));
  CHECK(dispatch->dst_access == (access_indirect_read | access_storage_read));
  // The next frame's reset waits for this frame's dispatch to have read its arguments (write after read).
  const Barrier* reset = barrier_on("reduce");
  REQUIRE(reset);
  CHECK((reset->src_stages & stage_indirect) != 0);
  CHECK(reset->old_layout == Layout::undefined);
  CHECK(reset->new_layout == Layout::undefined);
}
