# Pure math, no Vulkan: the single place for every formula (docs/design.md).
find_package(glm CONFIG REQUIRED)
add_library(vrg_optics STATIC
  anaglyph.cpp
  depth.cpp
  dof.cpp
  display.cpp
  distortion.cpp
  foveation.cpp
  foveation_gaze.cpp
  foveation_optimize.cpp
  gaussian.cpp
  head_pose.cpp
  hmd.cpp
  profile_load.cpp
  profile_overrides.cpp
  profile_parse.cpp
  projection.cpp
  stereo.cpp
)
target_link_libraries(vrg_optics PUBLIC vrg_core glm::glm)
