# What the tools share: opening a graph with its --set, --input and --swapchain arguments, the live-frame motion
# options, and the tracker as a frame's pose source.
add_library(vrg_tool_common STATIC
  graph_session.cpp
  tracker_input.cpp
)
target_include_directories(vrg_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vrg_tool_common PUBLIC vrg_executor vrg_passes vrg_io vrg_tracking_hidapi)
