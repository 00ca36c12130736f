# The graph compiler is GPU-free (tests/unit drives it with a fake registry); the executor links Vulkan.
add_library(vrg_graph STATIC
  access.cpp
  barrier_plan.cpp
  compiler.cpp
  context.cpp
  frame_source.cpp
  imports.cpp
  loader.cpp
  memory_plan.cpp
  names.cpp
  overrides.cpp
  params.cpp
  pass_kernel.cpp
  pass_schema.cpp
  plan.cpp
  report.cpp
  schedule.cpp
  shapes.cpp
)
target_link_libraries(vrg_graph PUBLIC vrg_core vrg_optics vrg_scene yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(vrg_graph PRIVATE VRGRAPH_CONFIG_DIR="${VRGRAPH_CONFIG_DIR}"
                                             VRGRAPH_BUILD_DIR="${PROJECT_BINARY_DIR}"
                                             VRGRAPH_EXE_TO_CONFIG_DIR="${VRGRAPH_EXE_TO_CONFIG_DIR}"
                                             VRGRAPH_INSTALLED_CONFIG_DIR="${VRGRAPH_INSTALL_FULL_CONFIG_DIR}")

add_library(vrg_executor STATIC
  executor.cpp
  frame_loop.cpp
  vk_barriers.cpp
)
target_link_libraries(vrg_executor PUBLIC vrg_graph vrg_gpu vrg_io)
