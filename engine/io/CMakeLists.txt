# Image files: EXR inputs and outputs, PNG previews, atomic replacement of output files.
add_library(vrg_io STATIC
  atomic_file.cpp
  exr.cpp
  image.cpp
  image_error.cpp
  pixels.cpp
  png.cpp
  svg_plot.cpp
)
# OpenEXR is public so tests can build EXR files with layouts the writer never makes (offset data windows, half Z,
# missing channels). stb is header-only and used in png.cpp alone, so it needs no target.
target_link_libraries(vrg_io PUBLIC vrg_core OpenEXR::OpenEXR)
