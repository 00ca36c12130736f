add_subdirectory(common)
add_subdirectory(vrgraph)
add_subdirectory(foveabench)
add_subdirectory(hmdview)
