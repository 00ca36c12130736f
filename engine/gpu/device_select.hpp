// Choice of the physical device for `--device auto|cpu|gpu|INDEX` (docs/design.md, engine rules). Pure logic over a
// list of candidates, so every rule and every error message is unit-tested without a Vulkan device; the Context
// builds the list from the real devices.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vrg::gpu {

struct DeviceCandidate {
  std::string name;             // VkPhysicalDeviceProperties::deviceName
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t api_version = 0;     // VK_MAKE_API_VERSION encoded
  bool suitable = false;        // has Vulkan 1.3, every required feature and a usable queue family
  std::string why_unsuitable;   // e.g. "missing feature synchronization2"; empty when suitable
};

// "discrete", "integrated", "virtual", "cpu" or "other".
std::string_view device_type_name(VkPhysicalDeviceType type);

// "1.3.230".
std::string api_version_string(uint32_t version);

// "0: llvmpipe (LLVM 15.0.6, 256 bits) (cpu), 1: Foo (discrete, unsuitable: missing feature maintenance4)", or
// "none" for an empty list. Every selection error ends with this list so the user sees what there is to choose.
std::string describe_candidates(const std::vector<DeviceCandidate>& devices);

// The index of the device `spec` selects:
//   "auto"  the first suitable device of the best type: discrete, then integrated, virtual, cpu, other
//   "cpu"   the first suitable CPU device (lavapipe)
//   "gpu"   the first suitable discrete device, else the first suitable integrated one
//   "N"     device N in enumeration order; it must exist and be suitable
// Throws vrg::InputError (exit 2) for a spec that is not one of these, an index out of range, an unsuitable index,
// and for cpu or gpu when no such device exists. Throws vrg::RuntimeFailure (exit 1) when "auto" finds no suitable
// device at all, since that is a broken installation rather than a bad argument.
size_t select_device(const std::vector<DeviceCandidate>& devices, std::string_view spec);

}  // namespace vrg::gpu
