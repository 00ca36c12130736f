#include "gpu_fixture.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include <unistd.h>
#include <random>

#include "graph/compiler.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "graph/loader.hpp"
#include "graph/overrides.hpp"
#include "passes/builtin.hpp"

namespace vrg::test {

gpu::Context& test_context() {
  static gpu::Context ctx([] {
    const std::string device = VRGRAPH_TEST_DEVICE;  // cpu, or gpu in the gpu preset (tests/CMakeLists.txt)
    if (device == "cpu") setenv("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", 0);
    return gpu::ContextOptions{device, true};
  }());
  return ctx;
}

std::map<std::string, io::ImageF> run_graph(const std::string& yaml, const std::map<std::string, io::ImageF>& inputs,
                                            int frames, const std::vector<std::string>& sets) {
  Diagnostics d;
  std::map<std::string, Extent> sizes;
  for (const auto& [name, img] : inputs) sizes[name] = img.extent();
  auto plan = graph::compile_graph_text(yaml, "test.yaml", sets, passes::builtin_registry(), d, sizes);
  INFO(d.format());
  REQUIRE(plan);
  gpu::Context& ctx = test_context();
  const int errors_before = ctx.validation_errors();
  std::map<std::string, io::ImageF> out;
  {
    graph::Executor ex(ctx, *plan);
    ex.upload_inputs(inputs);
    for (int f = 0; f < frames; ++f) ex.run_frame();
    for (const std::string& o : plan->outputs) out[o] = ex.read_output(o);
  }
  REQUIRE(ctx.validation_errors() == errors_before);
  return out;
}

io::ImageF random_image(uint32_t w, uint32_t h, int channels, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> k(0, 1024);
  io::ImageF img = io::ImageF::filled(w, h, channels);
  for (float& v : img.data) v = float(k(rng)) / 1024.0f;
  return img;
}

}  // namespace vrg::test
