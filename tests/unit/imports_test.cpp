// Graph outputs written into the caller's images, and outputs read back every frame, in the GPU-free compiler.
#include <catch2/catch.hpp>

#include "fake_passes.hpp"
#include "graph/loader.hpp"
#include "graph/report.hpp"

using namespace vrg;
using namespace vrg::graph;
using vrg::test::compile_text;

namespace {

const std::string kGraph = R"(vrgraph: 1
passes:
  - {name: make, type: source, out: {dst: image}}
  - {name: soften, type: filter, in: {src: image}, out: {dst: panel}}
outputs: [panel]
)";

bool has_error(const Diagnostics& d, const std::string& text) {
  UNSCOPED_INFO(d.format());
  for (const Diagnostic& x : d.all())
    if (x.severity == Severity::error && x.message.find(text) != std::string::npos) return true;
  return false;
}

ImportDesc storage_image(Format f) {
  ImportDesc d;
  d.format = f;
  d.usage = import_storage | import_transfer_src;
  d.leave = Layout::transfer_src;
  return d;
}

}  // namespace

TEST_CASE("an output the pass can write is written into the caller's image directly") {
  CompileOptions o;
  o.imports["panel"] = storage_image(Format::rgba16f);
  Diagnostics d;
  const auto plan = compile_text(kGraph, d, o);
  REQUIRE(plan);
  REQUIRE(plan->imports.size() == 1);
  CHECK(plan->imports[0].converted_by == -1);
  CHECK(plan->passes.size() == 2);
  const PlannedResource& r = plan->resources[size_t(plan->imports[0].resource)];
  CHECK(r.kind == ResourceKind::imported);
  CHECK(r.name == "panel");
  // Each frame: from the arrival layout (discarded), and at the end into the layout the caller wants.
  const PlannedStep& last = plan->steps.back();
  bool discards = false;
  for (const Barrier& b : last.barriers) discards |= b.resource == plan->imports[0].resource && b.old_layout == Layout::undefined;
  CHECK(discards);
  REQUIRE(plan->frame_end_barriers.size() == 1);
  CHECK(plan->frame_end_barriers[0].old_layout == Layout::general);
  CHECK(plan->frame_end_barriers[0].new_layout == Layout::transfer_src);
  CHECK(plan->readback_barriers.empty());  // the caller reads its own image
}

TEST_CASE("an output of another format gets an inserted conversion that check shows") {
  CompileOptions o;
  ImportDesc d8;
  d8.format = Format::bgra8_srgb;
  d8.leave = Layout::present_src;
  o.imports["panel"] = d8;
  Diagnostics d;
  const auto plan = compile_text(kGraph, d, o);
  REQUIRE(plan);
  REQUIRE(plan->passes.size() == 3);
  const PlannedPass& inserted = plan->passes.back();
  CHECK(inserted.name == "panel:present");
  CHECK(inserted.type == "present");
  CHECK(inserted.inserted_because == "the pass writes rgba16f and the image is bgra8_srgb");
  CHECK(plan->resources[size_t(inserted.inputs.at("src"))].name == "panel:src");
  CHECK(plan->resources[size_t(inserted.inputs.at("src"))].kind == ResourceKind::transient);
  CHECK(plan->resources[size_t(inserted.outputs.at("dst"))].kind == ResourceKind::imported);
  REQUIRE(plan->frame_end_barriers.size() == 1);
  CHECK(plan->frame_end_barriers[0].old_layout == Layout::color_attachment);
  CHECK(plan->frame_end_barriers[0].new_layout == Layout::present_src);
  const std::string text = plan_text(*plan);
  CHECK(text.find("panel:present present") != std::string::npos);
  CHECK(text.find("(inserted: the pass writes rgba16f and the image is bgra8_srgb)") != std::string::npos);
  CHECK(text.find("end of each frame, to the caller: 'panel' COLOR_ATTACHMENT -> PRESENT_SRC") != std::string::npos);
}

TEST_CASE("a rotating set or missing usage is converted, and each reason is given") {
  for (const auto& [desc, reason] :
       std::vector<std::pair<ImportDesc, std::string>>{
           {[] { ImportDesc d = storage_image(Format::rgba16f); d.rotating = true; return d; }(),
            "a different image each frame"},
           {[] { ImportDesc d = storage_image(Format::rgba16f); d.usage = import_color_attachment; return d; }(),
            "the image lacks storage usage"}}) {
    CompileOptions o;
    o.imports["panel"] = desc;
    Diagnostics d;
    const auto plan = compile_text(kGraph, d, o);
    REQUIRE(plan);
    REQUIRE(plan->imports.size() == 1);
    CHECK(plan->imports[0].converted_by == 2);
    CHECK(plan->imports[0].reason.find(reason) == 0);
  }
}

TEST_CASE("importing what is not an output is an error with a suggestion") {
  CompileOptions o;
  o.imports["panl"] = storage_image(Format::rgba16f);
  Diagnostics d;
  CHECK_FALSE(compile_text(kGraph, d, o));
  CHECK(has_error(d, "'panl' is not an output of the graph (did you mean 'panel'?)"));
}

TEST_CASE("outputs read back every frame are part of the frame's barriers") {
  CompileOptions o;
  o.readback_every_frame = true;
  Diagnostics d;
  const auto plan = compile_text(kGraph, d, o);
  REQUIRE(plan);
  REQUIRE(plan->frame_readback_barriers.size() == 1);
  CHECK(plan->frame_readback_barriers[0].new_layout == Layout::transfer_src);
  // The next frame's write of the output waits for that copy (steady state).
  const PlannedStep& write = plan->steps.back();
  bool waits_for_copy = false;
  for (const Barrier& b : write.barriers) waits_for_copy |= (b.src_stages & stage_copy) != 0;
  CHECK(waits_for_copy);
}

TEST_CASE("a pass type whose step has no record function is refused") {
  PassRegistry r;
  PassType t = test::fake_registry().all().front();  // "source"
  t.schema.record = nullptr;
  r.add(t);
  Diagnostics d;
  const GraphDesc g = parse_graph("vrgraph: 1\npasses:\n  - {name: a, type: source, out: {dst: x}}\noutputs: [x]\n",
                                  "t.yaml", d);
  CHECK_THROWS_WITH(compile_graph(g, r, {}, d), Catch::Contains("step 'main' has no record function"));
}
