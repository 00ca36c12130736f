add_executable(vrgraph
  main.cpp
  cmd_check.cpp
  cmd_run.cpp
  cmd_bench.cpp
  bench_throughput.cpp
  cmd_passes.cpp
  cmd_optics.cpp
  cmd_tradeoff.cpp
  cmd_track.cpp
)
target_link_libraries(vrgraph PRIVATE vrg_tool_common CLI11::CLI11)
target_compile_definitions(vrgraph PRIVATE VRGRAPH_CONFIG_DIR="${VRGRAPH_CONFIG_DIR}")
