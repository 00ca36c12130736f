# unit: no Vulkan device. gpu: lavapipe with validation (VK_ICD_FILENAMES and VRGRAPH_VALIDATION come from the
# test preset and are set again here so a plain ctest run is pinned the same way). cli: the tools end to end.
# VRGRAPH_TEST_DEVICE=gpu (the gpu preset) runs the GPU and CLI tests on the machine's GPU instead: nothing pins the
# loader to lavapipe, the GPU tests open --device gpu and the tools pick the GPU with --device auto. The tests that
# are about lavapipe itself (tests/gpu/context_test.cpp) still open it by name.
set(VRGRAPH_TEST_DEVICE "cpu" CACHE STRING "Device the GPU and CLI tests run on: cpu (lavapipe) or gpu")
set_property(CACHE VRGRAPH_TEST_DEVICE PROPERTY STRINGS cpu gpu)
if(VRGRAPH_TEST_DEVICE STREQUAL "cpu")
  set(VRG_TEST_ENV "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;VRGRAPH_VALIDATION=1")
elseif(VRGRAPH_TEST_DEVICE STREQUAL "gpu")
  set(VRG_TEST_ENV "VRGRAPH_VALIDATION=1")
else()
  message(FATAL_ERROR "VRGRAPH_TEST_DEVICE must be cpu or gpu, not '${VRGRAPH_TEST_DEVICE}'")
endif()

add_executable(vrg_unit_tests
  unit/barrier_alias_test.cpp
  unit/bad_input_test.cpp
  unit/compiler_test.cpp
  unit/distortion_test.cpp
  unit/docs_test.cpp
  unit/dof_optics_test.cpp
  unit/error_messages_test.cpp
  unit/fake_passes.cpp
  unit/foveation_gaze_test.cpp
  unit/foveation_test.cpp
  unit/imports_test.cpp
  unit/fuzz_exr_test.cpp
  unit/fuzz_graph_test.cpp
  unit/frustum_cull_test.cpp
  unit/io_test.cpp
  unit/live_inputs_test.cpp
  unit/loader_test.cpp
  unit/optics_test.cpp
  unit/output_batch_test.cpp
  unit/profile_test.cpp
  unit/scene_test.cpp
  unit/stream_summary_test.cpp
  unit/text_test.cpp
  unit/support_test.cpp
)
target_link_libraries(vrg_unit_tests PRIVATE vrg_graph vrg_passes vrg_io vrg_optics vrg_scene Catch2::Catch2WithMain)
target_compile_definitions(vrg_unit_tests PRIVATE VRGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
catch_discover_tests(vrg_unit_tests TEST_PREFIX "unit: " PROPERTIES ENVIRONMENT "${VRG_TEST_ENV}")

# engine/tracking, no Vulkan: its own executable because it links the scripted hidapi (unit/fake_hidapi.cpp) in place
# of the library, and so it builds alone for a sanitizer run.
add_library(vrg_fake_hidapi STATIC unit/fake_hidapi.cpp)
target_link_libraries(vrg_fake_hidapi PUBLIC vrg_tracking_hidapi_code)
add_executable(vrg_tracking_tests
  unit/tracking_fusion_test.cpp
  unit/tracking_fuzz_test.cpp
  unit/tracking_pose_source_test.cpp
  unit/tracking_recording_test.cpp
  unit/tracking_reports_test.cpp
  unit/tracking_stream_test.cpp
  unit/tracking_synthetic.cpp
)
target_link_libraries(vrg_tracking_tests PRIVATE vrg_fake_hidapi vrg_tracking Catch2::Catch2WithMain)
target_compile_definitions(vrg_tracking_tests PRIVATE VRGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
catch_discover_tests(vrg_tracking_tests TEST_PREFIX "unit: " PROPERTIES ENVIRONMENT "${VRG_TEST_ENV}")

add_executable(vrg_gpu_tests
  gpu/anaglyph_test.cpp
  gpu/context_test.cpp
  gpu/gaussian_test.cpp
  gpu/import_test.cpp
  gpu/gpu_fixture.cpp
  gpu/distort_test.cpp
  gpu/dof_test.cpp
  gpu/foveate_test.cpp
  gpu/foveation_test.cpp
  gpu/layer_read_test.cpp
  gpu/live_test.cpp
  gpu/param_range_test.cpp
  gpu/passes_test.cpp
  gpu/raster_test.cpp
  gpu/timewarp_test.cpp
)
target_link_libraries(vrg_gpu_tests PRIVATE vrg_executor vrg_passes vrg_optics Catch2::Catch2WithMain)
target_compile_definitions(vrg_gpu_tests PRIVATE VRGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                 VRGRAPH_TEST_DEVICE="${VRGRAPH_TEST_DEVICE}")
catch_discover_tests(vrg_gpu_tests TEST_PREFIX "gpu: " PROPERTIES ENVIRONMENT "${VRG_TEST_ENV}")

# Ends itself with a signal in the middle of writing an output (the signal cleanup test in cli/).
add_executable(vrg_signal_probe support/signal_probe.cpp)
target_link_libraries(vrg_signal_probe PRIVATE vrg_io)

add_executable(vrg_cli_tests cli/cli_test.cpp cli/bad_input_test.cpp cli/hmdview_test.cpp cli/install_test.cpp
                             cli/live_test.cpp cli/readme_test.cpp cli/run_tool.cpp cli/track_test.cpp)
target_link_libraries(vrg_cli_tests PRIVATE vrg_io Catch2::Catch2WithMain)
target_compile_definitions(vrg_cli_tests PRIVATE VRGRAPH_EXE="$<TARGET_FILE:vrgraph>"
                                                 HMDVIEW_EXE="$<TARGET_FILE:hmdview>"
                                                 FOVEABENCH_EXE="$<TARGET_FILE:foveabench>"
                                                 SIGNAL_PROBE_EXE="$<TARGET_FILE:vrg_signal_probe>"
                                                 CMAKE_COMMAND="${CMAKE_COMMAND}"
                                                 VRGRAPH_BUILD_DIR="${PROJECT_BINARY_DIR}"
                                                 VRGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vrg_cli_tests vrgraph foveabench hmdview vrg_signal_probe)
catch_discover_tests(vrg_cli_tests TEST_PREFIX "cli: " PROPERTIES ENVIRONMENT "${VRG_TEST_ENV}")

# The asan preset preloads this into every test (sanitizers/keep_loaded.cpp says why); it must not itself depend on
# the sanitizer runtimes, since the shells and tools the tests start get it too.
option(VRGRAPH_ASAN "Build for the asan preset (AddressSanitizer and UndefinedBehaviorSanitizer)" OFF)
if(VRGRAPH_ASAN)
  add_library(vrg_keep_loaded SHARED sanitizers/keep_loaded.cpp)
  target_compile_options(vrg_keep_loaded PRIVATE -fno-sanitize=all)
  target_link_options(vrg_keep_loaded PRIVATE -fno-sanitize=all)
  set_target_properties(vrg_keep_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(vrg_unit_tests vrg_keep_loaded)
endif()
