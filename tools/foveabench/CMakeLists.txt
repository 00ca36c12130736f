add_executable(foveabench
  main.cpp
  measure.cpp
  report.cpp
)
target_link_libraries(foveabench PRIVATE vrg_executor vrg_passes vrg_io CLI11::CLI11)
install(TARGETS foveabench)
