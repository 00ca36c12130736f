// The Vulkan instance, the chosen physical device, the logical device with its one queue, and the services every
// other GPU module needs from them: memory-type lookup, debug names and labels, and a blocking one-time submit.
// One Context per process; it is not copyable or movable, so the handles and the validation counters it hands out
// stay valid for its whole lifetime.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/debug.hpp"

namespace vrg::gpu {

struct ContextOptions {
  std::string device = "auto";  // --device: auto | cpu | gpu | INDEX (gpu/device_select.hpp)
  bool validation = false;      // also forced on when the environment has VRGRAPH_VALIDATION=1 (every test run)
  std::vector<std::string> instance_extensions;  // required, for example those GLFW needs for a window surface
  std::vector<std::string> device_extensions;    // required of the device, for example VK_KHR_swapchain
  // Called once the instance exists, before a device is chosen: a surface the chosen queue must be able to present
  // to (a device whose queue cannot is rejected, and the error says so). The Context owns it from then on and
  // destroys it before the instance.
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
};

// How many Vulkan objects of the kinds that cost at run time were created (memory allocations, pipelines,
// descriptor sets, command buffers): a live frame loop must create none after its first frame.
struct CreationCounts {
  uint64_t memory_allocations = 0;
  uint64_t pipelines = 0;
  uint64_t descriptor_sets = 0;
  uint64_t command_buffers = 0;
  bool operator==(const CreationCounts&) const = default;
};

class Context {
 public:
  // Throws vrg::InputError for a bad --device spec, vrg::RuntimeFailure for everything the environment lacks (no
  // Vulkan driver, no device, no validation layer when asked for one).
  explicit Context(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  // One queue of a family with graphics, compute and transfer: the whole graph runs in submission order on it.
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkCommandPool command_pool() const { return pool_; }  // resettable command buffers, on queue_family()
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const { return memory_; }

  // "llvmpipe (LLVM 15.0.6, 256 bits), cpu, Vulkan 1.3.230, Mesa 22.3.6 (LLVM 15.0.6)": what the tools print.
  std::string description() const;
  bool is_cpu() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }

  // Optional features, enabled when the device has them (half-precision variants of passes check these).
  bool shader_float16() const { return shader_float16_; }
  bool shader_int16() const { return shader_int16_; }
  // The largest single VkDeviceMemory the device allows (maintenance3).
  VkDeviceSize max_allocation_size() const { return max_allocation_size_; }

  // The surface of ContextOptions::make_surface (null without one); the queue can present to it.
  VkSurfaceKHR surface() const { return surface_; }

  // Counted by the engine's own creation paths (gpu/resources, gpu/pipeline_layout, the executor).
  const CreationCounts& creation_counts() const { return counts_; }
  void count_memory_allocation() const { ++counts_.memory_allocations; }
  void count_pipeline() const { ++counts_.pipelines; }
  void count_descriptor_set() const { ++counts_.descriptor_sets; }
  void count_command_buffers(uint32_t n) const { counts_.command_buffers += n; }
  VkDeviceSize min_uniform_offset_alignment() const { return properties_.limits.minUniformBufferOffsetAlignment; }

  bool validation_enabled() const { return validation_; }
  int validation_errors() const { return counters_->errors.load(); }
  int validation_warnings() const { return counters_->warnings.load(); }

  double timestamp_period_ns() const { return properties_.limits.timestampPeriod; }
  uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }  // 0: no timestamps on the queue

  // The first memory type allowed by `type_bits` that has all of `required`; throws vrg::RuntimeFailure if none.
  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const;
  // The same, also lacking every property in `excluded`; nullopt if none.
  std::optional<uint32_t> try_find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                               VkMemoryPropertyFlags excluded = 0) const;
  // True where every device-local memory type is also host-visible (integrated GPUs, CPU devices): there, data the
  // host writes once needs no staging copy.
  bool device_local_is_host_visible() const;

  // VK_EXT_debug_utils names and labels; no-ops when the extension is absent.
  void set_name(VkObjectType type, uint64_t handle, std::string_view name) const;
  template <class T>
  void name(T handle, VkObjectType type, std::string_view n) const {
    set_name(type, reinterpret_cast<uint64_t>(handle), n);
  }
  void begin_label(VkCommandBuffer cmd, std::string_view label) const;
  void end_label(VkCommandBuffer cmd) const;

  // Records with `record` into a one-time command buffer, submits it and waits on a fence (uploads, readbacks,
  // setup). Not for per-frame work. Not thread-safe: the queue is externally synchronized.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record);

 private:
  void create_instance(bool validation, const std::vector<std::string>& extensions);
  void choose_physical_device(const std::string& spec, const std::vector<std::string>& device_extensions);
  void create_device(const std::vector<std::string>& device_extensions);
  void destroy() noexcept;

  // Heap-allocated so the pointer given to the messenger never changes.
  std::unique_ptr<ValidationCounters> counters_ = std::make_unique<ValidationCounters>();
  DebugUtils debug_;
  bool validation_ = false;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  std::string driver_info_;
  bool shader_float16_ = false;
  bool shader_int16_ = false;
  bool portability_subset_ = false;
  VkDeviceSize max_allocation_size_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  uint32_t timestamp_valid_bits_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  mutable CreationCounts counts_;
};

}  // namespace vrg::gpu
