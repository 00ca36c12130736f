// Every pass at the ends of every numeric parameter range, on tiny images: an in-range value must give a finite
// image, or be refused with an error naming the pass; never NaN or Inf without a word. The value just inside each
// end of a number's range is run too, since that is where a square underflows (a Gaussian of sigma 1e-300).
// Every registered pass type needs a base graph here, so a new pass cannot miss the audit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/text.hpp"
#include "gpu_fixture.hpp"
#include "graph/compiler.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "passes/builtin.hpp"

using namespace vrg;

namespace {

// A graph in which pass `t` runs on tiny images, with its output a graph output.
struct Base {
  std::string yaml;
  std::vector<std::string> sets;
  std::map<std::string, io::ImageF> inputs;
};

io::ImageF depth_ramp(uint32_t w, uint32_t h) {
  io::ImageF z = io::ImageF::filled(w, h, 1);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) z.at(x, y, 0) = 300.0f + 100.0f * float(x);  // 300 mm to 3.4 m
  return z;
}

std::map<std::string, Base> bases() {
  const std::string pattern = "  - {name: p, type: pattern, out: {dst: a}, params: {kind: noise, size: [32, 16]}}\n";
  const std::string scene = "scene: {preset: single, tessellation: 2}\n";
  const std::vector<std::string> small_display{"display.resolution=[32, 16]"};
  std::map<std::string, Base> b;
  b["pattern"] = {"vrgraph: 1\npasses:\n  - {name: t, type: pattern, out: {dst: o}, params: {size: [16, 8]}}\n"
                  "outputs: [o]\n"};
  for (const char* type : {"gaussian", "convert", "copy"})
    b[type] = {"vrgraph: 1\npasses:\n" + pattern + "  - {name: t, type: " + type +
               ", in: {src: a}, out: {dst: o}}\noutputs: [o]\n"};
  b["anaglyph"] = {"vrgraph: 1\npasses:\n" + pattern +
                   "  - {name: q, type: pattern, out: {dst: c}, params: {kind: gradient, size: [32, 16]}}\n"
                   "  - {name: t, type: anaglyph, in: {left: a, right: c}, out: {dst: o}}\noutputs: [o]\n"};
  b["raster"] = {"vrgraph: 1\ndisplay: desktop_1080p_600mm\n" + scene +
                 "passes:\n  - {name: t, type: raster, out: {color: o}, params: {size: [32, 16]}}\noutputs: [o]\n"};
  b["foveated_raster"] = {"vrgraph: 1\ndisplay: desktop_1080p_600mm\n" + scene +
                              "passes:\n  - {name: t, type: foveated_raster, out: {dst: o}}\noutputs: [o]\n",
                          small_display};
  b["foveate"] = {"vrgraph: 1\ndisplay: desktop_1080p_600mm\npasses:\n" + pattern +
                      "  - {name: t, type: foveate, in: {src: a}, out: {dst: o}}\noutputs: [o]\n",
                  small_display};
  b["dof"] = {"vrgraph: 1\ndisplay: desktop_1080p_600mm\ninputs: {color: rgba, z: z}\npasses:\n"
              "  - {name: t, type: dof, in: {color: color, depth: z}, out: {dst: o}}\noutputs: [o]\n",
              small_display, {{"color", test::random_image(32, 16, 4, 7)}, {"z", depth_ramp(32, 16)}}};
  b["distort"] = {"vrgraph: 1\ndisplay: rift_cv1\n" + scene +
                      "passes:\n  - {name: l, type: raster, out: {color: a}, params: {eye: left}}\n"
                      "  - {name: r, type: raster, out: {color: c}, params: {eye: right}}\n"
                      "  - {name: t, type: distort, in: {left: a, right: c}, out: {dst: o}}\noutputs: [o]\n",
                  {"display.resolution=[64, 36]"}};
  return b;
}

std::string number(double v) { return short_number(v, 17); }

// The values to try for one parameter, as --set values: each end, and for a number the value just inside each end.
// An image size (`size`) is tried at 1x1 only: its upper end is the image limit, which the compiler checks.
std::vector<std::string> end_values(const graph::ParamSpec& p) {
  using graph::ParamType;
  std::vector<double> v;
  if (p.type == ParamType::number)
    v = {p.min, std::nextafter(p.min, p.max), std::nextafter(p.max, p.min), p.max};
  else if (p.type == ParamType::integer || p.type == ParamType::vec2)
    v = {p.min, p.max};
  else if (p.type == ParamType::ivec2)
    v = {p.min};
  std::vector<std::string> out;
  for (double x : v) {
    if (!std::isfinite(x)) continue;  // an unbounded end has no value to try
    const std::string s = number(x);
    out.push_back(p.type == ParamType::vec2 || p.type == ParamType::ivec2 ? "[" + s + ", " + s + "]" : s);
  }
  return out;
}

// Runs the base graph with the extra --set values; returns "" when the output is finite or the values were refused
// with an error naming the pass, else what went wrong. The base graph itself (no extra values) must run.
std::string try_values(const Base& base, const std::vector<std::string>& extra) {
  Diagnostics d;
  std::vector<std::string> sets = base.sets;
  sets.insert(sets.end(), extra.begin(), extra.end());
  std::map<std::string, Extent> sizes;
  for (const auto& [name, img] : base.inputs) sizes[name] = img.extent();
  auto plan = graph::compile_graph_text(base.yaml, "t.yaml", sets, passes::builtin_registry(), d, sizes);
  if (!plan) {
    const std::string text = d.format();
    if (extra.empty()) return "the base graph does not compile: " + text;
    return d.has_errors() && text.find("'t'") != std::string::npos ? "" : "refused without naming the pass: " + text;
  }
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  graph::Executor ex(ctx, *plan);
  ex.upload_inputs(base.inputs);
  ex.run_frame();
  const io::ImageF out = ex.read_output("o");
  if (ctx.validation_errors() != errors_before) return "validation errors";
  if (const size_t bad = out.nonfinite_count()) return std::to_string(bad) + " NaN or Inf values in the output";
  return "";
}

void audit(const std::string& type) {
  const auto all = bases();
  REQUIRE(all.count(type));
  const Base& base = all.at(type);
  CHECK(try_values(base, {}) == "");
  const graph::PassType* t = passes::builtin_registry().find(type);
  REQUIRE(t);
  size_t tried = 0, numeric = 0;
  for (const graph::ParamSpec& p : t->schema.params) {
    const std::vector<std::string> values = end_values(p);
    numeric += !values.empty();
    for (const std::string& v : values) {
      std::vector<std::string> sets{"t." + p.name + "=" + v};
      // The foveation passes take all of their sampling factors or none, increasing: sK under test is the outer
      // layer's, with the inner ones spread evenly between the fovea's 1 and it.
      if (p.name == "s2" || p.name == "s3" || p.name == "s4") {
        const int k = p.name[1] - '0';
        sets = {"t.layers=" + std::to_string(k)};
        for (int j = 2; j <= k; ++j)
          sets.push_back("t.s" + std::to_string(j) + "=" + number(1 + (std::stod(v) - 1) * (j - 1) / (k - 1)));
      }
      INFO("pass type " << type << ", --set " << sets.back());
      CHECK(try_values(base, sets) == "");
      ++tried;
    }
  }
  INFO(type << ": " << tried << " range ends tried");
  CHECK(tried >= numeric);
}

}  // namespace

TEST_CASE("every registered pass type has a base graph for the parameter range audit") {
  const auto all = bases();
  for (const std::string& type : passes::builtin_registry().type_names()) {
    INFO(type);
    CHECK(all.count(type) == 1);
  }
}

TEST_CASE("range ends: pattern") { audit("pattern"); }
TEST_CASE("range ends: gaussian") { audit("gaussian"); }
TEST_CASE("range ends: convert copy and anaglyph") {
  audit("convert");
  audit("copy");
  audit("anaglyph");
}
TEST_CASE("range ends: raster") { audit("raster"); }
TEST_CASE("range ends: foveated_raster") { audit("foveated_raster"); }
TEST_CASE("range ends: foveate") { audit("foveate"); }
TEST_CASE("range ends: dof") { audit("dof"); }
TEST_CASE("range ends: distort") { audit("distort"); }
