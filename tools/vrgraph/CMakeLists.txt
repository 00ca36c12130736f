add_executable(vrgraph
  main.cpp
  graph_session.cpp
  cmd_check.cpp
  cmd_run.cpp
  cmd_bench.cpp
  cmd_passes.cpp
  cmd_optics.cpp
  cmd_tradeoff.cpp
  out_dir.cpp
)
target_link_libraries(vrgraph PRIVATE vrg_executor vrg_passes vrg_io CLI11::CLI11)
install(TARGETS vrgraph)
