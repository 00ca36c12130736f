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
  out_dir.cpp
)
target_link_libraries(vrgraph PRIVATE vrg_tool_common CLI11::CLI11)
install(TARGETS vrgraph)
