# What the tools share: opening a graph with its --set, --input and --swapchain arguments, the live-frame motion
# options, the tracker as a frame's pose source, and the benchmarks' reference copy; and how every tool parses its command line and reports errors
# (tool_main.hpp, header only).
add_library(vrg_tool_main INTERFACE)
target_include_directories(vrg_tool_main INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vrg_tool_main INTERFACE vrg_core CLI11::CLI11)
add_library(vrg_tool_common STATIC
  copy_reference.cpp
  graph_session.cpp
  tracker_input.cpp
)
target_include_directories(vrg_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vrg_tool_common PUBLIC vrg_tool_main vrg_executor vrg_passes vrg_io vrg_tracking_hidapi)
