// Graph outputs written into images the caller owns (docs/live.md): directly by the last pass when it can, through
// the compiler's inserted conversion when the format, the usage or a rotating set rule that out. On lavapipe with
// validation; the caller's images are read back by the test itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "gpu/check.hpp"
#include "gpu/resources.hpp"
#include "gpu_fixture.hpp"
#include "graph/context.hpp"
#include "graph/executor.hpp"
#include "io/pixels.hpp"
#include "passes/builtin.hpp"

using namespace vrg;

namespace {

constexpr uint32_t W = 96, H = 54;

const std::string kGraph =
    "vrgraph: 1\nresources: {img: {size: [96, 54]}}\n"
    "passes:\n  - {name: img, type: pattern, out: {dst: img}, params: {kind: gradient}}\n"
    "  - {name: blur, type: gaussian, in: {src: img}, out: {dst: out}, params: {sigma: 1.5}}\n"
    "outputs: [out]\n";

graph::Plan compile_with(const std::map<std::string, graph::ImportDesc>& imports, bool every_frame = false) {
  Diagnostics d;
  auto plan = graph::compile_graph_text(kGraph, "import.yaml", {}, passes::builtin_registry(), d, {},
                                        [&](graph::CompileOptions& o) {
                                          o.imports = imports;
                                          o.readback_every_frame = every_frame;
                                        });
  INFO(d.format());
  REQUIRE(plan);
  return std::move(*plan);
}

// The caller's side: read an image it owns, which the frame left in TRANSFER_SRC.
io::ImageF read_image(gpu::Context& ctx, const gpu::Image& img) {
  const size_t bytes = size_t(img.extent().pixels()) * size_t(format_bytes_per_pixel(img.format()));
  gpu::Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "test readback");
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {img.extent().width, img.extent().height, 1};
    vkCmdCopyImageToBuffer(cmd, img.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1, &region);
  });
  const auto* p = static_cast<const uint8_t*>(staging.mapped());
  return io::unpack_pixels({p, size_t(bytes)}, img.format(), img.extent());
}

// The graph's own output, read back the usual way.
io::ImageF own_output() {
  const auto out = test::run_graph(kGraph);
  return out.at("out");
}

}  // namespace

TEST_CASE("an rgba16f storage image the caller owns is written directly by the last pass") {
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  graph::ImportDesc desc;
  desc.format = Format::rgba16f;
  desc.usage = graph::import_storage | graph::import_transfer_src;
  desc.leave = graph::Layout::transfer_src;
  const graph::Plan plan = compile_with({{"out", desc}});
  REQUIRE(plan.imports.size() == 1);
  CHECK(plan.imports[0].converted_by == -1);
  gpu::Image mine(ctx, Format::rgba16f, {W, H}, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "mine");
  mine.allocate_own_memory();
  graph::ExecutorOptions o;
  o.imports["out"] = {{mine.handle()}, {W, H}};
  {
    graph::Executor ex(ctx, plan, o);
    ex.upload_inputs({});
    for (int f = 0; f < 3; ++f) ex.submit({f});
    ex.finish();
  }
  CHECK(read_image(ctx, mine).data == own_output().data);
  CHECK(ctx.validation_errors() == errors_before);
}

TEST_CASE("a rotating set of bgra8_srgb images is written through the inserted conversion, sRGB encoded") {
  gpu::Context& ctx = test::test_context();
  const int errors_before = ctx.validation_errors();
  graph::ImportDesc desc;
  desc.format = Format::bgra8_srgb;
  desc.usage = graph::import_color_attachment | graph::import_transfer_src;
  desc.leave = graph::Layout::transfer_src;
  desc.rotating = true;
  const graph::Plan plan = compile_with({{"out", desc}});
  REQUIRE(plan.imports.size() == 1);
  REQUIRE(plan.imports[0].converted_by >= 0);
  std::vector<gpu::Image> set;
  std::vector<VkImage> handles;
  for (int i = 0; i < 3; ++i) {
    set.emplace_back(ctx, Format::bgra8_srgb, Extent{W, H},
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "swap " + std::to_string(i));
    set.back().allocate_own_memory();
    handles.push_back(set.back().handle());
  }
  {
    graph::Executor ex(ctx, plan);
    ex.bind_import("out", {handles, {W, H}});
    ex.upload_inputs({});
    for (int f = 0; f < 5; ++f) ex.submit({f}, {{{"out", uint32_t(f % 3)}}});
    ex.finish();
  }
  const io::ImageF want = own_output();
  for (const gpu::Image& img : set) {
    const io::ImageF got = read_image(ctx, img);  // the stored 8-bit values, sRGB encoded
    int worst = 0;
    for (size_t i = 0; i < got.data.size(); ++i) {
      if (i % 4 == 3) {
        CHECK(got.data[i] == 1.0f);  // opaque
        continue;
      }
      const double v = std::clamp(double(want.data[i]), 0.0, 1.0);
      const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
      worst = std::max(worst, int(std::abs(std::lround(got.data[i] * 255) - std::lround(encoded * 255))));
    }
    CHECK(worst <= 1);  // within one 8-bit step of the exact encoding
  }
  CHECK(ctx.validation_errors() == errors_before);
}

TEST_CASE("the conversion fits the graph's image into a caller's image of another size, aspect kept") {
  gpu::Context& ctx = test::test_context();
  graph::ImportDesc desc;
  desc.format = Format::rgba8;
  desc.usage = graph::import_color_attachment | graph::import_transfer_src;
  desc.leave = graph::Layout::transfer_src;
  desc.rotating = true;
  const graph::Plan plan = compile_with({{"out", desc}});
  gpu::Image wide(ctx, Format::rgba8, {2 * W, H}, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                  "wide");
  wide.allocate_own_memory();
  {
    graph::Executor ex(ctx, plan);
    ex.bind_import("out", {{wide.handle()}, {2 * W, H}});
    ex.upload_inputs({});
    ex.run_frame({0});
  }
  const io::ImageF got = read_image(ctx, wide);
  // Same height: the image sits in the middle, W pixels wide, black bars of W/2 either side.
  CHECK(got.at(W / 4, H / 2, 0) == 0.0f);
  CHECK(got.at(2 * W - W / 4, H / 2, 0) == 0.0f);
  CHECK(got.at(W, H / 2, 0) > 0.0f);
}
