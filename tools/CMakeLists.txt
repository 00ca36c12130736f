add_subdirectory(vrgraph)
add_subdirectory(foveabench)
