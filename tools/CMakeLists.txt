# Every tool is built into one folder, build/PRESET/bin, which `./run.sh` tells the user to put on PATH.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_subdirectory(common)
add_subdirectory(vrgraph)
add_subdirectory(foveabench)
add_subdirectory(hmdview)
