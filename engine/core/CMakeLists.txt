add_library(vrg_core STATIC
  csv.cpp
  diagnostics.cpp
  format.cpp
  json_text.cpp
  printable.cpp
  program_path.cpp
  read_file.cpp
  spelling.cpp
  stats.cpp
  stream_summary.cpp
  text.cpp
  yaml_util.cpp
)
target_include_directories(vrg_core PUBLIC ${CMAKE_SOURCE_DIR}/engine ${CMAKE_SOURCE_DIR})
target_compile_features(vrg_core PUBLIC cxx_std_20)
target_link_libraries(vrg_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json)
