# Image files: EXR inputs and outputs, PNG previews, atomic replacement of output files.
add_library(vrg_io STATIC
  atomic_file.cpp
  exr.cpp
  exr_header.cpp
  image.cpp
  image_error.cpp
  output_batch.cpp
  pixels.cpp
  png.cpp
  signal_cleanup.cpp
  svg_plot.cpp
  temp_file.cpp
)
# OpenEXR is public so tests can build EXR files with layouts the writer never makes (offset data windows, half Z,
# missing channels). stb is header-only and used in png.cpp alone, so it needs no target.
target_link_libraries(vrg_io PUBLIC vrg_core OpenEXR::OpenEXR)
