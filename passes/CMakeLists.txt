# One folder per pass type: its schema (slots, parameters, shapes, steps) and its GPU kernel.
add_library(vrg_passes STATIC
  builtin.cpp
  common.cpp
  anaglyph/anaglyph.cpp
  convert/convert.cpp
  copy/copy.cpp
  distort/distort.cpp
  distort/timewarp.cpp
  foveated_raster/layer_tiles.cpp
  dof/dof.cpp
  foveate/foveate.cpp
  foveated_raster/composite.cpp
  foveated_raster/foveated_raster.cpp
  foveated_raster/layer_input.cpp
  foveated_raster/layer_resolve.cpp
  foveated_raster/layers.cpp
  gaussian/gaussian.cpp
  gaussian/separable_blur.cpp
  pattern/pattern.cpp
  present/present.cpp
  raster/camera.cpp
  raster/mesh_library.cpp
  raster/raster.cpp
  raster/scene_renderer.cpp
)
target_link_libraries(vrg_passes PUBLIC vrg_graph vrg_gpu vrg_optics vrg_scene vrg_shaders)
