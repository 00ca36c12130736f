#include "gpu/device_select.hpp"

#include <charconv>
#include <initializer_list>
#include <optional>

#include "core/diagnostics.hpp"

namespace vrg::gpu {

std::string_view device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

std::string api_version_string(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

std::string describe_candidates(const std::vector<DeviceCandidate>& devices) {
  if (devices.empty()) return "none";
  std::string out;
  for (size_t i = 0; i < devices.size(); ++i) {
    const DeviceCandidate& d = devices[i];
    if (i > 0) out += ", ";
    out += std::to_string(i) + ": " + d.name + " (" + std::string(device_type_name(d.type));
    if (!d.suitable) out += ", unsuitable: " + (d.why_unsuitable.empty() ? std::string("unknown") : d.why_unsuitable);
    out += ")";
  }
  return out;
}

namespace {

// The first suitable device of the first type in `order` that has one.
std::optional<size_t> first_of_types(const std::vector<DeviceCandidate>& devices,
                                     std::initializer_list<VkPhysicalDeviceType> order) {
  for (VkPhysicalDeviceType type : order)
    for (size_t i = 0; i < devices.size(); ++i)
      if (devices[i].suitable && devices[i].type == type) return i;
  return std::nullopt;
}

// Whether any device, suitable or not, has one of these types: tells "none there" from "none usable".
bool any_of_types(const std::vector<DeviceCandidate>& devices, std::initializer_list<VkPhysicalDeviceType> types) {
  for (const DeviceCandidate& d : devices)
    for (VkPhysicalDeviceType type : types)
      if (d.type == type) return true;
  return false;
}

// A plain decimal index: digits only, so "-1", "+1", " 1" and "1x" are rejected as bad specs, not misread.
std::optional<unsigned long long> parse_index(std::string_view spec) {
  if (spec.empty()) return std::nullopt;
  for (char c : spec)
    if (c < '0' || c > '9') return std::nullopt;
  unsigned long long value = 0;
  auto [end, ec] = std::from_chars(spec.data(), spec.data() + spec.size(), value);
  if (ec == std::errc::result_out_of_range) return ~0ull;  // still an index, just out of range
  if (ec != std::errc() || end != spec.data() + spec.size()) return std::nullopt;
  return value;
}

[[noreturn]] void fail_input(std::string_view spec, const std::string& what,
                             const std::vector<DeviceCandidate>& devices) {
  throw vrg::InputError("--device " + std::string(spec) + ": " + what + "; devices: " + describe_candidates(devices));
}

}  // namespace

size_t select_device(const std::vector<DeviceCandidate>& devices, std::string_view spec) {
  if (spec == "auto") {
    auto chosen = first_of_types(devices, {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU,
                                           VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU, VK_PHYSICAL_DEVICE_TYPE_CPU,
                                           VK_PHYSICAL_DEVICE_TYPE_OTHER});
    if (!chosen)
      throw vrg::RuntimeFailure("--device auto: no suitable Vulkan 1.3 device; devices: " +
                                describe_candidates(devices) +
                                " (install mesa-vulkan-drivers for the lavapipe CPU device)");
    return *chosen;
  }
  if (spec == "cpu") {
    auto chosen = first_of_types(devices, {VK_PHYSICAL_DEVICE_TYPE_CPU});
    if (!chosen)
      fail_input(spec,
                 std::string(any_of_types(devices, {VK_PHYSICAL_DEVICE_TYPE_CPU}) ? "no suitable" : "no") +
                     " CPU device found (lavapipe is in mesa-vulkan-drivers)",
                 devices);
    return *chosen;
  }
  if (spec == "gpu") {
    std::initializer_list<VkPhysicalDeviceType> gpus = {VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU,
                                                        VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU};
    auto chosen = first_of_types(devices, gpus);
    if (!chosen) fail_input(spec, any_of_types(devices, gpus) ? "no suitable GPU found" : "no GPU found", devices);
    return *chosen;
  }
  std::optional<unsigned long long> index = parse_index(spec);
  if (!index)
    throw vrg::InputError("--device: expected auto, cpu, gpu or a device index, got '" + std::string(spec) + "'");
  if (*index >= devices.size())
    fail_input(spec, "no device with index " + std::string(spec) + " (there are " + std::to_string(devices.size()) + ")",
               devices);
  const DeviceCandidate& d = devices[*index];
  if (!d.suitable)
    fail_input(spec, "device " + std::to_string(*index) + " (" + d.name + ") is unsuitable: " + d.why_unsuitable,
               devices);
  return static_cast<size_t>(*index);
}

}  // namespace vrg::gpu
