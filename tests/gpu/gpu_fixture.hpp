// Runs small graphs on lavapipe with validation (synchronization validation on) for the GPU tests.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gpu/context.hpp"
#include "io/image.hpp"
#include "../support/temp_dir.hpp"  // temp_dir

namespace vrg::test {

// One validated lavapipe context per test process.
gpu::Context& test_context();

// Compiles `yaml` with the built-in passes, uploads `inputs`, runs `frames` frames and returns every output.
// Fails the test (REQUIRE) on compile errors and on any new validation error.
std::map<std::string, io::ImageF> run_graph(const std::string& yaml, const std::map<std::string, io::ImageF>& inputs = {},
                                            int frames = 1, const std::vector<std::string>& sets = {});


// Random values k/1024 in [0, 1]: exactly representable in half and float, so inputs carry no rounding.
io::ImageF random_image(uint32_t w, uint32_t h, int channels, unsigned seed);

}  // namespace vrg::test
