add_executable(foveabench
  main.cpp
  measure.cpp
  report.cpp
)
target_link_libraries(foveabench PRIVATE vrg_executor vrg_passes vrg_io vrg_tool_common)
install(TARGETS foveabench)
