# Pure math, no Vulkan: the single place for every formula (DESIGN.md).
add_library(vrg_optics STATIC
  gaussian.cpp
)
target_link_libraries(vrg_optics PUBLIC vrg_core)
