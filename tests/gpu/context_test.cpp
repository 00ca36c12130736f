// engine/gpu: device selection rules (pure logic, no device), result names and error messages, and a real Context
// on lavapipe with validation on: a synchronization2 clear-and-readback round trip must return the cleared value
// with zero validation errors.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "gpu/check.hpp"
#include "gpu/context.hpp"
#include "gpu/debug.hpp"
#include "gpu/device_select.hpp"
#include "gpu/formats.hpp"
#include "gpu/resources.hpp"

using namespace vrg::gpu;
using Catch::Matchers::Contains;

namespace {

DeviceCandidate candidate(std::string name, VkPhysicalDeviceType type, bool suitable = true,
                          std::string why = "") {
  return {std::move(name), type, VK_API_VERSION_1_3, suitable, std::move(why)};
}

const DeviceCandidate lavapipe = candidate("llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU);
const DeviceCandidate igpu = candidate("Intel UHD 630", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU);
const DeviceCandidate dgpu = candidate("Radeon RX 7600", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
const DeviceCandidate old_dgpu = candidate("Old GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, false,
                                           "missing feature synchronization2");

std::string input_error_message(const std::vector<DeviceCandidate>& devices, std::string_view spec) {
  try {
    select_device(devices, spec);
  } catch (const vrg::InputError& e) {
    return e.what();
  }
  FAIL("expected vrg::InputError for --device " << spec);
  return {};
}

// Tests pin lavapipe (docs/platform.md); the environment may already say so.
ContextOptions lavapipe_options() {
  const char* icd = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";
  if (std::filesystem::exists(icd)) setenv("VK_ICD_FILENAMES", icd, 0);
  ContextOptions options;
  options.device = "cpu";
  options.validation = true;
  return options;
}

}  // namespace

TEST_CASE("auto device selection prefers discrete then integrated then virtual then cpu", "[gpu][select]") {
  CHECK(select_device({lavapipe, igpu, dgpu}, "auto") == 2);
  CHECK(select_device({lavapipe, igpu}, "auto") == 1);
  CHECK(select_device({lavapipe, candidate("virt", VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU)}, "auto") == 1);
  CHECK(select_device({lavapipe}, "auto") == 0);
  CHECK(select_device({dgpu, candidate("second", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)}, "auto") == 0);
}

TEST_CASE("auto cpu and gpu skip unsuitable devices", "[gpu][select]") {
  CHECK(select_device({old_dgpu, lavapipe}, "auto") == 1);
  CHECK(select_device({old_dgpu, igpu, lavapipe}, "gpu") == 1);
  auto old_cpu = candidate("old cpu", VK_PHYSICAL_DEVICE_TYPE_CPU, false, "Vulkan 1.2.0 only, 1.3 required");
  CHECK(select_device({old_cpu, dgpu, lavapipe}, "cpu") == 2);
  CHECK_THAT(input_error_message({old_dgpu, lavapipe}, "gpu"), Contains("no suitable GPU found"));
}

TEST_CASE("auto with no suitable device is a runtime failure listing the devices", "[gpu][select]") {
  CHECK_THROWS_WITH(select_device({old_dgpu}, "auto"),
                    Contains("no suitable Vulkan 1.3 device") &&
                        Contains("0: Old GPU (discrete, unsuitable: missing feature synchronization2)"));
  CHECK_THROWS_AS(select_device({}, "auto"), vrg::RuntimeFailure);
}

TEST_CASE("cpu picks the first CPU device and gpu the best GPU", "[gpu][select]") {
  CHECK(select_device({dgpu, lavapipe, igpu}, "cpu") == 1);
  CHECK(select_device({igpu, lavapipe, dgpu}, "gpu") == 2);
  CHECK(select_device({lavapipe, igpu}, "gpu") == 1);
  CHECK_THAT(input_error_message({dgpu, igpu}, "cpu"), Contains("--device cpu: no CPU device found"));
}

TEST_CASE("gpu with only a CPU device is an input error listing the devices", "[gpu][select]") {
  CHECK(input_error_message({lavapipe}, "gpu") ==
        "--device gpu: no GPU found; devices: 0: llvmpipe (LLVM 15.0.6, 256 bits) (cpu)");
}

TEST_CASE("an unknown device spec is an input error", "[gpu][select]") {
  for (const char* spec : {"foo", "", "-1", "+1", " 1", "1x", "GPU"})
    CHECK(input_error_message({lavapipe}, spec) ==
          "--device: expected auto, cpu, gpu or a device index, got '" + std::string(spec) + "'");
}

TEST_CASE("a device index selects that device and must be in range and suitable", "[gpu][select]") {
  CHECK(select_device({lavapipe, dgpu}, "1") == 1);
  CHECK(select_device({lavapipe, dgpu}, "0") == 0);
  CHECK_THAT(input_error_message({lavapipe}, "3"),
             Contains("--device 3: no device with index 3") && Contains("devices: 0: llvmpipe"));
  CHECK_THAT(input_error_message({lavapipe}, "99999999999999999999999"), Contains("no device with index"));
  CHECK_THAT(input_error_message({lavapipe, old_dgpu}, "1"),
             Contains("device 1 (Old GPU) is unsuitable: missing feature synchronization2"));
}

TEST_CASE("Vulkan results have their enumerator names", "[gpu][check]") {
  CHECK(vk_result_name(VK_SUCCESS) == "VK_SUCCESS");
  CHECK(vk_result_name(VK_ERROR_OUT_OF_DEVICE_MEMORY) == "VK_ERROR_OUT_OF_DEVICE_MEMORY");
  CHECK(vk_result_name(VK_ERROR_DEVICE_LOST) == "VK_ERROR_DEVICE_LOST");
  CHECK(vk_result_name(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS) == "VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS");
  CHECK(vk_result_name(VK_PIPELINE_COMPILE_REQUIRED) == "VK_PIPELINE_COMPILE_REQUIRED");
  CHECK(vk_result_name(static_cast<VkResult>(-4242)) == "VkResult(-4242)");
}

TEST_CASE("a failed Vulkan call throws a runtime failure naming call result and repository-relative line",
          "[gpu][check]") {
  CHECK(source_relative_path("/home/x/vrgraph/engine/gpu/resources.cpp") == "engine/gpu/resources.cpp");
  CHECK(source_relative_path("/a/b/passes/blur/blur.cpp") == "passes/blur/blur.cpp");
  CHECK(source_relative_path("tools/vrgraph/main.cpp") == "tools/vrgraph/main.cpp");
  auto failing = [] { return VK_ERROR_OUT_OF_DEVICE_MEMORY; };
  try {
    VK_CHECK(failing());
    FAIL("VK_CHECK did not throw");
  } catch (const vrg::RuntimeFailure& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains("failing() failed with VK_ERROR_OUT_OF_DEVICE_MEMORY at tests/gpu/context_test.cpp:"));
    CHECK(msg.find("/tests/") == std::string::npos);
  }
  auto incomplete = [] { return VK_INCOMPLETE; };
  CHECK_NOTHROW([&] { VK_CHECK(incomplete()); }());  // positive results are statuses, not errors
}

TEST_CASE("graph formats map to their Vulkan formats", "[gpu][formats]") {
  CHECK(to_vk_format(vrg::Format::rgba8) == VK_FORMAT_R8G8B8A8_UNORM);
  CHECK(to_vk_format(vrg::Format::rgba16f) == VK_FORMAT_R16G16B16A16_SFLOAT);
  CHECK(to_vk_format(vrg::Format::rgba32f) == VK_FORMAT_R32G32B32A32_SFLOAT);
  CHECK(to_vk_format(vrg::Format::r32f) == VK_FORMAT_R32_SFLOAT);
  CHECK(to_vk_format(vrg::Format::d32) == VK_FORMAT_D32_SFLOAT);
  CHECK(format_aspect(vrg::Format::d32) == VK_IMAGE_ASPECT_DEPTH_BIT);
  CHECK(format_aspect(vrg::Format::r32f) == VK_IMAGE_ASPECT_COLOR_BIT);
}

TEST_CASE("a validated lavapipe context clears an aliased image and reads it back without validation errors",
          "[gpu][context]") {
  Context ctx(lavapipe_options());
  REQUIRE(ctx.is_cpu());
  REQUIRE(ctx.validation_enabled());
  CHECK_THAT(ctx.description(), Contains("llvmpipe") && Contains(", cpu, Vulkan 1.3"));
  CHECK(ctx.timestamp_valid_bits() > 0);
  CHECK(ctx.timestamp_period_ns() > 0.0);

  const vrg::Extent extent{37, 19};  // odd sizes: no accidental alignment
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
  Image image(ctx, vrg::Format::rgba32f, extent, usage, "cleared");
  const VkMemoryRequirements req = image.requirements();
  MemoryBlock block(ctx, req.size, req.memoryTypeBits, "transient block");
  image.bind(block.handle(), 0);
  REQUIRE(image.has_view());
  Image depth(ctx, vrg::Format::d32, extent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, "depth");
  depth.allocate_own_memory();
  REQUIRE(depth.has_view());
  Buffer readback(ctx, extent.pixels() * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "readback");
  std::memset(readback.mapped(), 0, readback.size());

  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    ScopedLabel label(ctx, cmd, "clear and read back");
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    record_barriers(cmd, {whole_image_barrier(image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
                                              VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                              VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL)});

    const VkClearColorValue color{{0.25f, 0.5f, 0.75f, 1.0f}};
    vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &color, 1, &range);

    record_barriers(cmd, {whole_image_barrier(image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                              VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                                              VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)});

    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1, &region);

    buffer_barrier(cmd, readback, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });

  const float* texels = static_cast<const float*>(readback.mapped());
  int wrong = 0;
  for (uint64_t i = 0; i < extent.pixels(); ++i)
    if (texels[4 * i] != 0.25f || texels[4 * i + 1] != 0.5f || texels[4 * i + 2] != 0.75f || texels[4 * i + 3] != 1.0f)
      ++wrong;
  CHECK(wrong == 0);
  CHECK(ctx.validation_errors() == 0);
  CHECK(ctx.validation_warnings() == 0);
}

TEST_CASE("static buffers hold their data whether written through a mapping or staged", "[gpu][context]") {
  Context ctx(lavapipe_options());
  // 1000 distinct words, an odd count so no copy is accidentally a multiple of a block.
  std::vector<uint32_t> data(1000);
  for (size_t i = 0; i < data.size(); ++i) data[i] = uint32_t(i * 2654435761u);
  const VkDeviceSize bytes = data.size() * sizeof(uint32_t);
  for (Staging staging : {Staging::automatic, Staging::staged}) {
    INFO((staging == Staging::staged ? "staged" : "automatic"));
    Buffer b = Buffer::with_data(ctx, data.data(), bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "static", staging);
    // lavapipe's memory is all host-visible: automatic maps it, staged must not.
    CHECK(b.host_visible() == (staging == Staging::automatic));
    Buffer readback(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "static readback");
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      const VkBufferCopy region{0, 0, bytes};
      vkCmdCopyBuffer(cmd, b.handle(), readback.handle(), 1, &region);
      buffer_barrier(cmd, readback, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    CHECK(std::memcmp(readback.mapped(), data.data(), size_t(bytes)) == 0);
  }
  CHECK(ctx.validation_errors() == 0);
}

TEST_CASE("resources are move-only owners", "[gpu][context]") {
  Context ctx(lavapipe_options());
  Buffer a(ctx, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "a");
  VkBuffer handle = a.handle();
  Buffer b(std::move(a));
  CHECK(b.handle() == handle);
  CHECK(a.handle() == VK_NULL_HANDLE);
  Buffer c(ctx, 64, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "c");
  c = std::move(b);
  CHECK(c.handle() == handle);
  CHECK(c.size() == 256);

  Image i(ctx, vrg::Format::r32f, {1, 1}, VK_IMAGE_USAGE_STORAGE_BIT, "one pixel");
  CHECK_THROWS_WITH(i.view(), Contains("no memory is bound"));
  i.allocate_own_memory();
  Image j(std::move(i));
  CHECK(j.has_view());
  CHECK(j.extent() == vrg::Extent{1, 1});
  CHECK_THROWS_WITH(j.bind(VK_NULL_HANDLE, 0), Contains("already bound"));
  CHECK(ctx.validation_errors() == 0);
}

TEST_CASE("resource errors say what was asked for", "[gpu][context]") {
  Context ctx(lavapipe_options());
  CHECK_THROWS_AS(Image(ctx, vrg::Format::rgba16f, {0, 4}, VK_IMAGE_USAGE_STORAGE_BIT, "empty"), vrg::InputError);
  CHECK_THROWS_WITH(Image(ctx, vrg::Format::rgba16f, {100000, 4}, VK_IMAGE_USAGE_STORAGE_BIT, "huge"),
                    Contains("image 'huge' (rgba16f, 100000x4, storage): larger than the device's maximum"));
  CHECK_THROWS_AS(Image(ctx, vrg::Format::rgba16f, {100000, 4}, VK_IMAGE_USAGE_STORAGE_BIT, "huge"),
                  vrg::InputError);
  CHECK_THROWS_WITH(Image(ctx, vrg::Format::d32, {4, 4}, VK_IMAGE_USAGE_STORAGE_BIT, "depth storage"),
                    Contains("not supported"));
  CHECK_THROWS_WITH(ctx.find_memory_type(0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT),
                    Contains("no Vulkan memory type is device-local"));
  CHECK_THROWS_AS(Buffer(ctx, 0, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "nothing"), vrg::RuntimeFailure);
  CHECK_THROWS_WITH(MemoryBlock(ctx, VkDeviceSize(1) << 40, 1, "too big"), Contains("largest allocation"));
  CHECK(ctx.validation_errors() == 0);
}

TEST_CASE("a bad device index fails context creation with an input error", "[gpu][context]") {
  ContextOptions options = lavapipe_options();
  options.device = std::to_string(7);  // (a string literal here trips GCC 12 PR105329, a bogus -Wrestrict)
  CHECK_THROWS_AS(Context(options), vrg::InputError);
}

TEST_CASE("VRGRAPH_VALIDATION=1 forces validation on", "[gpu][context]") {
  ContextOptions options = lavapipe_options();
  options.validation = false;
  setenv("VRGRAPH_VALIDATION", "1", 1);
  Context ctx(options);
  CHECK(ctx.validation_enabled());
}

TEST_CASE("the validation messenger counts errors", "[gpu][context]") {
  Context ctx(lavapipe_options());
  REQUIRE(ctx.validation_errors() == 0);
  // A zero-sized buffer violates VUID-VkBufferCreateInfo-size-00912.
  std::fprintf(stderr, "(the next validation error is expected)\n");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;
  info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(ctx.device(), &info, nullptr, &buffer) == VK_SUCCESS && buffer)
    vkDestroyBuffer(ctx.device(), buffer, nullptr);
  CHECK(ctx.validation_errors() >= 1);
}

TEST_CASE("synchronization validation reports a missing barrier", "[gpu][context]") {
  Context ctx(lavapipe_options());
  Buffer buffer(ctx, 1024, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "hazard");
  std::fprintf(stderr, "(the next validation error, a write-after-write hazard, is expected)\n");
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 1u);
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 2u);  // no barrier between the two writes
  });
  CHECK(ctx.validation_errors() >= 1);
}

namespace {

// Sets an environment variable for one scope and restores the previous value, so the tests after it are unaffected.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("no Vulkan driver is a runtime failure that says what to install", "[gpu][context]") {
  ContextOptions options = lavapipe_options();
  ScopedEnv icd("VK_ICD_FILENAMES", "/nonexistent/vrgraph_icd.json");
  CHECK_THROWS_WITH(Context(options), Contains("no Vulkan driver found") && Contains("install mesa-vulkan-drivers"));
  CHECK_THROWS_AS(Context(options), vrg::RuntimeFailure);
}

TEST_CASE("validation without the validation layer is a runtime failure that says what to install",
          "[gpu][context]") {
  ContextOptions options = lavapipe_options();
  ScopedEnv layers("VK_LAYER_PATH", "/nonexistent/vrgraph_layers");
  CHECK_THROWS_WITH(Context(options),
                    "validation requested but VK_LAYER_KHRONOS_validation is not installed (apt-get install "
                    "vulkan-validationlayers)");
}

TEST_CASE("a Vulkan driver without devices is a runtime failure that says what to install", "[gpu][context]") {
  // Mesa's Intel ICD loads everywhere but has no device on a machine without Intel graphics (docs/platform.md).
  const char* intel = "/usr/share/vulkan/icd.d/intel_icd.x86_64.json";
  if (!std::filesystem::exists(intel)) return;
  ContextOptions options = lavapipe_options();
  ScopedEnv icd("VK_ICD_FILENAMES", intel);
  try {
    Context ctx(options);
    WARN("this machine has an Intel Vulkan device; the no-device message was not exercised");
  } catch (const vrg::RuntimeFailure& e) {
    CHECK_THAT(e.what(), Contains("no Vulkan devices found") && Contains("install mesa-vulkan-drivers"));
  } catch (const vrg::InputError& e) {
    WARN("this machine has an Intel Vulkan device but not a CPU one: " << e.what());
  }
}

TEST_CASE("a required device extension the device lacks rejects it and the error says which", "[gpu][context]") {
  ContextOptions options = lavapipe_options();
  options.device_extensions = {"VK_VRGRAPH_no_such_extension"};
  CHECK_THROWS_WITH(Context(options), Contains("unsuitable: missing extension VK_VRGRAPH_no_such_extension"));
  options.device = "auto";
  CHECK_THROWS_AS(Context(options), vrg::RuntimeFailure);
}

TEST_CASE("a required instance extension that is missing is a runtime failure naming it", "[gpu][context]") {
  ContextOptions options = lavapipe_options();
  options.instance_extensions = {"VK_VRGRAPH_no_such_surface"};
  CHECK_THROWS_WITH(Context(options), Contains("the Vulkan instance has no VK_VRGRAPH_no_such_surface"));
}

TEST_CASE("the context counts what it creates, and a one-time submission creates a command buffer", "[gpu][context]") {
  Context ctx(lavapipe_options());
  const CreationCounts before = ctx.creation_counts();
  ctx.submit_and_wait([](VkCommandBuffer) {});
  CHECK(ctx.creation_counts().command_buffers == before.command_buffers + 1);
  Buffer b(ctx, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, "counted");
  CHECK(ctx.creation_counts().memory_allocations == before.memory_allocations + 1);
}
