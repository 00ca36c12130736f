# The demo scene: teapot tessellation, presets and the `scene:` reader (docs/shading.md).
find_package(glm CONFIG REQUIRED)

# The patch data is embedded as a raw string literal so the binary needs no data files at run time. file(READ)
# does not make CMake watch the file, hence CMAKE_CONFIGURE_DEPENDS: editing the data re-runs the configure step.
set(VRG_TEAPOT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/utah_teapot.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${VRG_TEAPOT_DATA})
file(READ ${VRG_TEAPOT_DATA} VRG_TEAPOT_TEXT)
if(VRG_TEAPOT_TEXT MATCHES "\\)TEAPOT\"")
  message(FATAL_ERROR "${VRG_TEAPOT_DATA} contains the raw string delimiter )TEAPOT\"")
endif()
configure_file(teapot_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp @ONLY)

add_library(vrg_scene STATIC
  bezier.cpp
  motion.cpp
  presets.cpp
  read_scene.cpp
  scene_math.cpp
  teapot.cpp
  teapot_parse.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/teapot_data.cpp
)
target_link_libraries(vrg_scene PUBLIC vrg_core vrg_optics glm::glm)
