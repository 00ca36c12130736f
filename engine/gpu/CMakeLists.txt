# Vulkan: instance and device selection, memory and images, debug names (docs/design.md, repository layout).
add_library(vrg_gpu STATIC
  check.cpp
  compute_kernel.cpp
  context.cpp
  debug.cpp
  device_probe.cpp
  device_select.cpp
  formats.cpp
  graphics_pipeline.cpp
  pipeline_layout.cpp
  resources.cpp
  swapchain.cpp
  uniform_ring.cpp
)
target_link_libraries(vrg_gpu PUBLIC vrg_core vrg_shaders Vulkan::Vulkan)
