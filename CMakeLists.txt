cmake_minimum_required(VERSION 3.25)
project(vrgraph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Debian's glslang config does not find Threads itself (docs/platform.md, build recipes).
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

option(VRGRAPH_TESTS "Build the tests" ON)

# -Wno-restrict: GCC 12 reports false -Wrestrict positives inside libstdc++ string code at -O2.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers -Wno-restrict)

# Where the tools look for profiles (engine/graph/context.cpp, default_config_dirs): beside their own executable
# (PREFIX/bin/../share/vrgraph/configs), the source tree's configs/ when they run from this build tree, then the
# configured install prefix.
include(GNUInstallDirs)
set(VRGRAPH_CONFIG_DIR "${CMAKE_SOURCE_DIR}/configs")
set(VRGRAPH_INSTALL_CONFIG_DIR "${CMAKE_INSTALL_DATADIR}/vrgraph/configs")
set(VRGRAPH_INSTALL_FULL_CONFIG_DIR "${CMAKE_INSTALL_FULL_DATADIR}/vrgraph/configs")
file(RELATIVE_PATH VRGRAPH_EXE_TO_CONFIG_DIR "${CMAKE_INSTALL_FULL_BINDIR}" "${VRGRAPH_INSTALL_FULL_CONFIG_DIR}")

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(passes)
add_subdirectory(tools)
# cmake --install build/release --prefix P: the tools in P/bin (installed by tools/*/CMakeLists.txt), the profiles
# and graphs in P/share/vrgraph/configs, the README and docs/ in P/share/doc/vrgraph.
install(DIRECTORY configs/ DESTINATION ${VRGRAPH_INSTALL_CONFIG_DIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

if(VRGRAPH_TESTS)
  find_package(Catch2 2 CONFIG REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
