add_subdirectory(vrgraph)
