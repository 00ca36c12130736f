#include "fake_passes.hpp"

#include "graph/loader.hpp"

namespace vrg::test {
namespace {

using namespace graph;

const std::vector<Format> kColor{Format::rgba8, Format::rgba16f, Format::rgba32f, Format::r32f};

OutputShape like(const ShapeQuery& q, const std::string& slot) {
  const ImageShape& s = q.inputs.at(slot);
  return {s.format, false, s.size, true};
}

PassType make(std::string type, std::vector<SlotSpec> in, std::vector<SlotSpec> out,
              std::function<OutputShape(const ShapeQuery&, const std::string&)> shape) {
  PassSchema s;
  s.type = std::move(type);
  s.inputs = std::move(in);
  s.outputs = std::move(out);
  s.output_shape = std::move(shape);
  s.record = [](PassKernel&, const StepRecording&) {};  // GPU-free: never recorded
  return {s, nullptr};
}

}  // namespace

const PassRegistry& fake_registry() {
  static const PassRegistry r = [] {
    PassRegistry reg;
    PassType source = make("source", {}, {{"dst", Use::storage_write, kColor, "image"}}, [](const ShapeQuery& q, const std::string&) {
      const Vec2 s = q.params.vec2("size");
      return OutputShape{Format::rgba16f, false, Extent{uint32_t(s[0]), uint32_t(s[1])}, false};
    });
    source.schema.params = {{"size", ParamType::ivec2, "px", 1, 16384, ParamValue{Vec2{64, 32}}, "", "size"},
                            {"gain", ParamType::number, "", 0, 10, ParamValue{1.0}, "", "gain"}};
    reg.add(source);
    reg.add(make("filter", {{"src", Use::storage_read, kColor, "input"}}, {{"dst", Use::storage_write, kColor, "output"}},
                 [](const ShapeQuery& q, const std::string&) { return like(q, "src"); }));
    PassType raster = make("raster", {},
                           {{"color", Use::color_attachment, {Format::rgba16f}, "color"},
                            {"depth", Use::depth_attachment, {Format::d32}, "depth"}},
                           [](const ShapeQuery&, const std::string& slot) {
                             return OutputShape{slot == "depth" ? Format::d32 : Format::rgba16f, true, {64, 32}, false};
                           });
    raster.schema.kind = PassKind::raster;
    reg.add(raster);
    std::vector<Format> any = kColor;
    any.push_back(Format::d32);
    reg.add(make("sampler", {{"src", Use::sampled_read, any, "input"}}, {{"dst", Use::storage_write, kColor, "output"}},
                 [](const ShapeQuery& q, const std::string&) {
                   OutputShape o = like(q, "src");
                   o.format = Format::rgba16f;
                   return o;
                 }));
    SlotSpec b{"b", Use::storage_read, kColor, "second"};
    b.same_size_as = "a";
    reg.add(make("mix", {{"a", Use::storage_read, kColor, "first"}, b}, {{"dst", Use::storage_write, kColor, "output"}},
                 [](const ShapeQuery& q, const std::string&) { return like(q, "a"); }));
    // The compiler's conversion into an imported image (passes/present), as the real one declares it.
    PassType present = make("present", {{"src", Use::sampled_read, kColor, "input"}},
                            {{"dst", Use::color_attachment, {Format::rgba8, Format::rgba16f, Format::bgra8_srgb}, "output"}},
                            [](const ShapeQuery& q, const std::string&) { return like(q, "src"); });
    present.schema.internal = true;
    present.schema.kind = PassKind::raster;
    reg.add(present);
    PassType probe = make("probe", {{"src", Use::storage_read, kColor, "input"}}, {}, nullptr);
    probe.schema.side_effect = true;
    reg.add(probe);
    // Two pass types that name two of their own images alike, which the compiler must refuse.
    PassType clash = make("clash", {}, {{"tmp", Use::storage_write, kColor, "required output"}},
                          [](const ShapeQuery&, const std::string&) { return OutputShape{Format::rgba16f, true, {8, 8}, true}; });
    clash.schema.scratch = [](const ShapeQuery&) {
      return std::vector<ScratchSpec>{{"tmp", {Format::rgba32f, {8, 8}}}};
    };
    reg.add(clash);
    PassType twice = make("twice", {}, {{"dst", Use::storage_write, kColor, "output"}},
                          [](const ShapeQuery&, const std::string&) { return OutputShape{Format::rgba16f, true, {8, 8}, true}; });
    twice.schema.scratch = [](const ShapeQuery&) {
      return std::vector<ScratchSpec>{{"state", {Format::rgba32f, {8, 8}}}, {"state", {Format::rgba32f, {8, 8}}, true}};
    };
    reg.add(twice);
    return reg;
  }();
  return r;
}

std::optional<Plan> compile_text(const std::string& yaml, Diagnostics& diag, const CompileOptions& options) {
  const GraphDesc g = parse_graph(yaml, "test.yaml", diag);
  if (diag.has_errors()) return std::nullopt;
  return compile_graph(g, fake_registry(), options, diag);
}

}  // namespace vrg::test
