# Head tracking over HID (docs/tracking.md): no Vulkan. vrg_tracking holds everything but the calls into hidapi,
# which live in vrg_tracking_hidapi so tests can link a scripted implementation of the hidapi C functions instead
# of the library (there are no /dev/hidraw nodes on the test machines).
find_package(glm CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)

add_library(vrg_tracking STATIC
  clock.cpp
  enumeration.cpp
  fusion.cpp
  host_time_map.cpp
  live_pose_source.cpp
  open_pose_source.cpp
  orientation.cpp
  packed_vector.cpp
  pose_tracker.cpp
  prediction.cpp
  recorded_device.cpp
  recording.cpp
  replay_pose_source.cpp
  report_queue.cpp
  rift_features.cpp
  rift_models.cpp
  rift_reports.cpp
  sensor_decoder.cpp
  sensor_stream.cpp
  timestamp_unwrap.cpp
  tracker_spec.cpp
)
target_link_libraries(vrg_tracking PUBLIC vrg_core vrg_io glm::glm Threads::Threads)

# The hidapi-calling code, compiled once: the tools link it with hidapi, the tests with their fake.
add_library(vrg_tracking_hidapi_code OBJECT hidapi_device.cpp)
target_include_directories(vrg_tracking_hidapi_code PUBLIC ${HIDAPI_INCLUDE_DIRS})
target_link_libraries(vrg_tracking_hidapi_code PUBLIC vrg_tracking)

add_library(vrg_tracking_hidapi STATIC $<TARGET_OBJECTS:vrg_tracking_hidapi_code>)
target_link_libraries(vrg_tracking_hidapi PUBLIC vrg_tracking PRIVATE PkgConfig::HIDAPI)
