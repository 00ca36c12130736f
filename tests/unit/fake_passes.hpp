// A pass registry for GPU-free compiler tests: small schemas shaped like the real passes, with no kernels
// (the model is Filament's no-op backend tests).
#pragma once

#include <string>

#include "core/diagnostics.hpp"
#include "graph/compiler.hpp"

namespace vrg::test {

// source: no inputs, out dst (rgba16f, size from param `size`, default [64, 32]).
// filter: in src, out dst like src (compute storage).
// raster: out color (color attachment) and depth (d32 depth attachment, required), raster kind.
// sampler: in src (sampled read, any color or d32), out dst like src.
// mix: in a, b (b same size as a), out dst like a.
// probe: in src, no outputs, side effect (never culled).
// present: internal (the compiler inserts it): in src (sampled), out dst (color attachment).
// clash: a required output slot 'tmp' and a scratch image 'tmp' (both PASS.tmp). twice: a scratch image and a
// history both named 'state'.
const graph::PassRegistry& fake_registry();

// Compiles YAML text with the fake registry; the diagnostics are returned through `diag`.
std::optional<graph::Plan> compile_text(const std::string& yaml, Diagnostics& diag,
                                        const graph::CompileOptions& options = {});

}  // namespace vrg::test
