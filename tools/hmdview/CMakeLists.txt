find_package(glfw3 CONFIG REQUIRED)
add_executable(hmdview
  main.cpp
  display.cpp
  frame_stats.cpp
  head_input.cpp
  screenshot.cpp
  window.cpp
)
target_link_libraries(hmdview PRIVATE vrg_tool_common glfw CLI11::CLI11)
install(TARGETS hmdview)
