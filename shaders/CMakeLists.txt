# GLSL compiled to SPIR-V at build time and embedded in the binaries. A GLSL error fails the build; glslangValidator
# prints the shader file and line. Variants differ by -D defines (an imageLoad needs a format qualifier on lavapipe,
# docs/platform.md), so one source serves every input format.
set(VRG_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(VRG_SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${VRG_SPIRV_DIR})
file(GLOB VRG_SHADER_INCLUDES ${VRG_SHADER_DIR}/*.glsl)
set(VRG_SHADER_HEADERS "")
set(VRG_SHADER_NAMES "")

# vrg_shader(NAME SOURCE file.comp [DEFINES A=1 B=2])
function(vrg_shader name)
  cmake_parse_arguments(S "" "SOURCE" "DEFINES" ${ARGN})
  set(defs "")
  foreach(d ${S_DEFINES})
    list(APPEND defs "-D${d}")
  endforeach()
  set(header ${VRG_SPIRV_DIR}/${name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.3 ${defs} --vn spirv_${name}
            -o ${header} ${VRG_SHADER_DIR}/${S_SOURCE}
    DEPENDS ${VRG_SHADER_DIR}/${S_SOURCE} ${VRG_SHADER_INCLUDES}
    COMMENT "GLSL ${S_SOURCE} -> ${name}"
    VERBATIM)
  set(VRG_SHADER_HEADERS ${VRG_SHADER_HEADERS} ${header} PARENT_SCOPE)
  set(VRG_SHADER_NAMES ${VRG_SHADER_NAMES} ${name} PARENT_SCOPE)
endfunction()

# Image formats a shader can read: the graph format name and its GLSL qualifier.
set(VRG_READ_FORMATS rgba8:rgba8 rgba16f:rgba16f rgba32f:rgba32f r32f:r32f)

foreach(pair ${VRG_READ_FORMATS})
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 fmt)
  list(GET parts 1 qual)
  vrg_shader(copy_${fmt} SOURCE copy.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(convert_${fmt} SOURCE convert.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(anaglyph_${fmt} SOURCE anaglyph.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(distort_${fmt} SOURCE distort.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(distort_lut_${fmt} SOURCE distort.comp DEFINES IN_FORMAT=${qual} USE_LUT=1)
  vrg_shader(dof_gather_${fmt} SOURCE dof_gather.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(dof_half_${fmt} SOURCE dof_half.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(dof_upsample_${fmt} SOURCE dof_upsample.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(foveate_downsample_${fmt} SOURCE foveate_downsample.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(foveate_composite_${fmt} SOURCE foveate_composite.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(foveate_upsample_${fmt} SOURCE foveate_upsample.comp DEFINES IN_FORMAT=${qual})
  vrg_shader(gaussian_blocked_x_${fmt} SOURCE gaussian_blocked.comp DEFINES IN_FORMAT=${qual} AXIS_X=1)
  vrg_shader(gaussian_blocked_y_${fmt} SOURCE gaussian_blocked.comp DEFINES IN_FORMAT=${qual} AXIS_X=0)
  vrg_shader(gaussian_generic_x_${fmt} SOURCE gaussian_generic.comp DEFINES IN_FORMAT=${qual} AXIS_X=1)
  vrg_shader(gaussian_generic_y_${fmt} SOURCE gaussian_generic.comp DEFINES IN_FORMAT=${qual} AXIS_X=0)
endforeach()
# Readers of a foveated layer set (shaders/foveated_layers.glsl): foveated_raster's color layers are rgba16f, its
# view depth layers r32f.
foreach(fmt rgba16f r32f)
  vrg_shader(distort_layered_${fmt} SOURCE distort.comp DEFINES IN_FORMAT=${fmt} LAYERED=1)
  vrg_shader(distort_lut_layered_${fmt} SOURCE distort.comp DEFINES IN_FORMAT=${fmt} USE_LUT=1 LAYERED=1)
  vrg_shader(convert_layered_${fmt} SOURCE convert.comp DEFINES IN_FORMAT=${fmt} LAYERED=1)
endforeach()
vrg_shader(distort_mesh_layered_frag SOURCE distort_mesh.frag DEFINES LAYERED=1)
# Depth of field over a view depth layer set (shaders/dof.glsl, LAYERED_DEPTH), and the sharp copy its gather reads
# when the color is one (in dof's output formats).
# The layers follow each shader's own bindings (passes/dof: with_depth_layers).
vrg_shader(dof_focus_layered SOURCE dof_focus.comp DEFINES LAYERED_DEPTH=1 IN_FORMAT=r32f LAYER_BINDING=3)
vrg_shader(dof_tiles_layered SOURCE dof_tiles.comp DEFINES LAYERED_DEPTH=1 IN_FORMAT=r32f LAYER_BINDING=4 TILES_BINDING=8)
vrg_shader(dof_distances_layered SOURCE dof_distances.comp DEFINES LAYERED_DEPTH=1 IN_FORMAT=r32f LAYER_BINDING=3)
foreach(fmt rgba16f rgba32f)
  vrg_shader(dof_sharp_${fmt} SOURCE dof_sharp.comp DEFINES IN_FORMAT=${fmt})
endforeach()
vrg_shader(pattern SOURCE pattern.comp)
vrg_shader(dof_tiles SOURCE dof_tiles.comp)
vrg_shader(dof_tiles_distances SOURCE dof_tiles.comp DEFINES WRITE_DISTANCES=1)
vrg_shader(dof_focus SOURCE dof_focus.comp)
vrg_shader(distort_lut SOURCE distort_lut.comp)
vrg_shader(dof_dilate SOURCE dof_dilate.comp)
vrg_shader(dof_distances SOURCE dof_distances.comp)
vrg_shader(dof_reduce SOURCE dof_reduce.comp)
vrg_shader(foveate_composite_into_r32f SOURCE foveate_composite.comp DEFINES IN_FORMAT=r32f DST_FORMAT=r32f)
vrg_shader(raster_vert SOURCE raster.vert)
vrg_shader(distort_mesh_vert SOURCE distort_mesh.vert)
vrg_shader(distort_mesh_frag SOURCE distort_mesh.frag)
vrg_shader(raster_frag SOURCE raster.frag)
vrg_shader(raster_shade SOURCE raster_shade.comp)
vrg_shader(present_vert SOURCE present.vert)
vrg_shader(present_frag SOURCE present.frag)

# The table from shader name to SPIR-V words.
set(table ${CMAKE_CURRENT_BINARY_DIR}/spirv_table.cpp)
set(includes "")
set(entries "")
foreach(n ${VRG_SHADER_NAMES})
  string(APPEND includes "#include \"spirv/${n}.h\"\n")
  string(APPEND entries "    {\"${n}\", {spirv_${n}, sizeof(spirv_${n}) / sizeof(uint32_t)}},\n")
endforeach()
file(CONFIGURE OUTPUT ${table}.in CONTENT "// Generated by shaders/CMakeLists.txt.
#include <cstdint>
#include \"shaders/spirv.hpp\"
@includes@
namespace vrg::shaders {
const std::map<std::string_view, std::span<const uint32_t>>& spirv_table() {
  static const std::map<std::string_view, std::span<const uint32_t>> table{
@entries@  };
  return table;
}
}  // namespace vrg::shaders
" @ONLY)
configure_file(${table}.in ${table} COPYONLY)

add_library(vrg_shaders STATIC ${table} spirv.cpp ${VRG_SHADER_HEADERS})
target_include_directories(vrg_shaders PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vrg_shaders PUBLIC vrg_core)
