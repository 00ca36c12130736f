#include "gpu/context.hpp"

#include <cstdlib>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "gpu/check.hpp"
#include "gpu/device_probe.hpp"
#include "gpu/device_select.hpp"

namespace vrg::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
// submit_and_wait is for setup work; anything this slow is a hung device, and the contract forbids hanging.
constexpr uint64_t kFenceTimeoutNs = 300ull * 1000 * 1000 * 1000;

bool env_forces_validation() {
  const char* v = std::getenv("VRGRAPH_VALIDATION");
  return v && *v && std::string(v) != "0";
}

std::vector<std::string> instance_extensions(const char* layer) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, nullptr));
  std::vector<VkExtensionProperties> props(count);
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, props.data()));
  std::vector<std::string> names;
  for (uint32_t i = 0; i < count; ++i) names.emplace_back(props[i].extensionName);
  return names;
}

bool contains(const std::vector<std::string>& names, std::string_view name) {
  for (const std::string& n : names)
    if (n == name) return true;
  return false;
}

bool has_layer(const char* name) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  for (uint32_t i = 0; i < count; ++i)
    if (std::string_view(layers[i].layerName) == name) return true;
  return false;
}

}  // namespace

Context::Context(const ContextOptions& options) {
  // The destructor does not run for a throwing constructor, so release whatever was created before rethrowing.
  try {
    create_instance(options.validation || env_forces_validation(), options.instance_extensions);
    if (options.make_surface) surface_ = options.make_surface(instance_);
    choose_physical_device(options.device, options.device_extensions);
    create_device(options.device_extensions);
  } catch (...) {
    destroy();
    throw;
  }
}

Context::~Context() { destroy(); }

void Context::create_instance(bool validation, const std::vector<std::string>& required) {
  uint32_t loader_version = VK_API_VERSION_1_0;
  VK_CHECK(vkEnumerateInstanceVersion(&loader_version));
  if (loader_version < VK_API_VERSION_1_3)
    throw vrg::RuntimeFailure("the Vulkan loader is version " + api_version_string(loader_version) +
                              ", vrgraph needs 1.3 (install libvulkan1 >= 1.3)");

  std::vector<const char*> layers;
  std::vector<std::string> available = instance_extensions(nullptr);
  if (validation) {
    if (!has_layer(kValidationLayer))
      throw vrg::RuntimeFailure(
          "validation requested but VK_LAYER_KHRONOS_validation is not installed (apt-get install "
          "vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    for (std::string& e : instance_extensions(kValidationLayer)) available.push_back(std::move(e));
  }

  std::vector<const char*> extensions;
  for (const std::string& e : required) {
    if (!contains(available, e))
      throw vrg::RuntimeFailure("the Vulkan instance has no " + e + " (needed for a window; is a display there?)");
    extensions.push_back(e.c_str());
  }
  const bool debug_utils = contains(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (validation && !debug_utils)
    throw vrg::RuntimeFailure("validation requested but VK_EXT_debug_utils is unavailable, so validation messages "
                              "could not be reported");
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  // Portability drivers (MoltenVK) are only listed with this flag; elsewhere it changes nothing.
  if (contains(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    info.flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }

  // Chain: instance -> validation features -> messenger. The messenger in the chain reports problems of
  // vkCreateInstance itself; synchronization validation is what catches a missing or wrong barrier.
  VkDebugUtilsMessengerCreateInfoEXT messenger_info = messenger_create_info(counters_.get());
  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messenger_info;
  if (validation) {
    if (contains(available, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    info.pNext = &features;
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vrgraph";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "vrgraph";
  app.engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.apiVersion = VK_API_VERSION_1_3;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  VkResult r = vkCreateInstance(&info, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw vrg::RuntimeFailure(
        "no Vulkan driver found (vkCreateInstance failed with VK_ERROR_INCOMPATIBLE_DRIVER): install "
        "mesa-vulkan-drivers for the lavapipe CPU device, and if VK_ICD_FILENAMES is set, check that it names an "
        "existing ICD file such as /usr/share/vulkan/icd.d/lvp_icd.x86_64.json");
  VK_CHECK(r);
  validation_ = validation;
  if (debug_utils) debug_ = DebugUtils::load(instance_);
  if (validation && debug_.available())
    VK_CHECK(debug_.create_messenger(instance_, &messenger_info, nullptr, &messenger_));
}

void Context::choose_physical_device(const std::string& spec, const std::vector<std::string>& device_extensions) {
  std::vector<VkPhysicalDevice> devices;
  VkResult r = VK_INCOMPLETE;
  while (r == VK_INCOMPLETE) {  // the count can change between the two calls (hot-plug)
    uint32_t count = 0;
    r = vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    // The loader answers VK_ERROR_INITIALIZATION_FAILED when its drivers found no device at all.
    if (r == VK_ERROR_INITIALIZATION_FAILED) count = 0;
    else VK_CHECK(r);
    devices.resize(count);
    r = count == 0 ? VK_SUCCESS : vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    VK_CHECK(r);
    devices.resize(count);
  }
  if (devices.empty())
    throw vrg::RuntimeFailure(
        "no Vulkan devices found: install mesa-vulkan-drivers for the lavapipe CPU device, and if VK_ICD_FILENAMES "
        "is set, check that it names an ICD with a device");

  std::vector<DeviceProbe> probes;
  std::vector<DeviceCandidate> candidates;
  for (VkPhysicalDevice d : devices) {
    probes.push_back(probe_device(d, {device_extensions, surface_}));
    candidates.push_back(probes.back().candidate);
  }
  size_t chosen = select_device(candidates, spec);
  const DeviceProbe& p = probes[chosen];
  physical_ = devices[chosen];
  vkGetPhysicalDeviceProperties(physical_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
  driver_info_ = p.driver_info;
  shader_float16_ = p.shader_float16;
  shader_int16_ = p.shader_int16;
  portability_subset_ = p.portability_subset;
  max_allocation_size_ = p.max_allocation_size;
  queue_family_ = p.queue_family;
  timestamp_valid_bits_ = p.timestamp_valid_bits;
}

void Context::create_device(const std::vector<std::string>& device_extensions) {
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  f13.maintenance4 = VK_TRUE;  // glslang's SPIR-V 1.6 uses LocalSizeId (docs/platform.md)
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  f12.pNext = &f13;
  f12.timelineSemaphore = VK_TRUE;
  f12.shaderFloat16 = shader_float16_ ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  f2.pNext = &f12;
  f2.features.shaderStorageImageWriteWithoutFormat = VK_TRUE;
  f2.features.shaderInt16 = shader_int16_ ? VK_TRUE : VK_FALSE;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  // The spec requires enabling VK_KHR_portability_subset wherever a device advertises it.
  std::vector<const char*> extensions;
  if (portability_subset_) extensions.push_back("VK_KHR_portability_subset");
  for (const std::string& e : device_extensions) extensions.push_back(e.c_str());

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &f2;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(physical_, &info, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VK_CHECK(vkCreateCommandPool(device_, &pool_info, nullptr, &pool_));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device_, &fence_info, nullptr, &fence_));

  name(device_, VK_OBJECT_TYPE_DEVICE, "vrgraph device");
  name(queue_, VK_OBJECT_TYPE_QUEUE, "vrgraph queue");
  name(pool_, VK_OBJECT_TYPE_COMMAND_POOL, "vrgraph command pool");
  name(fence_, VK_OBJECT_TYPE_FENCE, "submit_and_wait fence");
}

void Context::destroy() noexcept {
  if (device_) {
    vkDeviceWaitIdle(device_);  // result ignored: nothing better to do in teardown than destroy anyway
    if (fence_) vkDestroyFence(device_, fence_, nullptr);
    if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (messenger_) debug_.destroy_messenger(instance_, messenger_, nullptr);
  if (instance_) vkDestroyInstance(instance_, nullptr);
  fence_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
  messenger_ = VK_NULL_HANDLE;
  surface_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

std::string Context::description() const {
  return std::string(properties_.deviceName) + ", " + std::string(device_type_name(properties_.deviceType)) +
         ", Vulkan " + api_version_string(properties_.apiVersion) + (driver_info_.empty() ? "" : ", " + driver_info_);
}

std::optional<uint32_t> Context::try_find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                                      VkMemoryPropertyFlags excluded) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = memory_.memoryTypes[i].propertyFlags;
    if ((type_bits & (1u << i)) && (flags & required) == required && (flags & excluded) == 0) return i;
  }
  return std::nullopt;
}

bool Context::device_local_is_host_visible() const {
  return !try_find_memory_type(~0u, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const {
  if (auto type = try_find_memory_type(type_bits, required)) return *type;
  std::string want;
  auto add = [&](VkMemoryPropertyFlags bit, const char* what) {
    if (required & bit) want += std::string(want.empty() ? "" : "|") + what;
  };
  add(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, "device-local");
  add(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, "host-visible");
  add(VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, "host-coherent");
  add(VK_MEMORY_PROPERTY_HOST_CACHED_BIT, "host-cached");
  add(VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT, "lazily-allocated");
  if (want.empty()) want = "any";
  throw vrg::RuntimeFailure("no Vulkan memory type is " + want + " among the allowed types (mask " +
                            std::to_string(type_bits) + ") on " + std::string(properties_.deviceName));
}

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  count_command_buffers(1);
  // Freed on every path, including a throwing `record`, except while the GPU may still be executing it.
  struct Release {
    VkDevice device;
    VkCommandPool pool;
    VkCommandBuffer cmd;
    bool pending = false;
    ~Release() {
      if (!pending) vkFreeCommandBuffers(device, pool, 1, &cmd);
    }
  } release{device_, pool_, cmd};
  name(cmd, VK_OBJECT_TYPE_COMMAND_BUFFER, "submit_and_wait");

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));

  VK_CHECK(vkResetFences(device_, 1, &fence_));
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  VK_CHECK(vkQueueSubmit2(queue_, 1, &submit, fence_));
  release.pending = true;
  VkResult r = vkWaitForFences(device_, 1, &fence_, VK_TRUE, kFenceTimeoutNs);
  if (r == VK_TIMEOUT)
    throw vrg::RuntimeFailure("GPU work submitted with submit_and_wait did not finish within " +
                              std::to_string(kFenceTimeoutNs / 1000000000) + " s (the device hangs)");
  VK_CHECK(r);
  release.pending = false;
}

}  // namespace vrg::gpu
