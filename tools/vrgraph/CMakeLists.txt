add_executable(vrgraph
  main.cpp
  graph_session.cpp
  cmd_check.cpp
  cmd_run.cpp
  cmd_bench.cpp
  bench_throughput.cpp
  tracker_input.cpp
  cmd_passes.cpp
  cmd_optics.cpp
  cmd_tradeoff.cpp
  cmd_track.cpp
)
target_link_libraries(vrgraph PRIVATE vrg_executor vrg_passes vrg_io vrg_tracking_hidapi CLI11::CLI11)
target_compile_definitions(vrgraph PRIVATE VRGRAPH_CONFIG_DIR="${VRGRAPH_CONFIG_DIR}")
