// How every tool ends: its command line parsed by CLI11, then its work run with what escapes it reported one way. Bad input (InputError: a graph, a profile, an image, a command line) prints its diagnostics
// and a count and exits 2; a failure of the machine (RuntimeFailure, out of memory) exits 1; anything else is an
// internal error, 1. Every message is made printable first (core/printable.hpp): paths and names come from the
// user.
#pragma once

#include <cstdio>
#include <new>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/diagnostics.hpp"
#include "core/printable.hpp"

namespace vrg::tool {

// Parses the command line of `tool`; an exit status when the tool is done (help shown, or a bad command line).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* tool) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\nRun '%s --help' for usage.\n", tool, printable(e.what()).c_str(), tool);
    return int(ExitCode::invalid_input);
  }
  return std::nullopt;
}

// Runs `body` (returning the tool's exit status) and reports what escapes it.
template <class Body>
int run_reporting_errors(const char* tool, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fputs(e.diagnostics().format().c_str(), stderr);
    const int n = e.diagnostics().error_count();
    std::fprintf(stderr, "%s: %d error%s\n", tool, n, n == 1 ? "" : "s");
    return int(ExitCode::invalid_input);
  } catch (const RuntimeFailure& e) {
    std::fprintf(stderr, "%s: error: %s\n", tool, printable(e.what()).c_str());
    return int(ExitCode::runtime_failure);
  } catch (const std::bad_alloc&) {  // where no with_memory_context (core/out_of_memory.hpp) said what it was for
    std::fprintf(stderr, "%s: error: out of memory\n", tool);
    return int(ExitCode::runtime_failure);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", tool, printable(e.what()).c_str());
    return int(ExitCode::runtime_failure);
  }
}

}  // namespace vrg::tool
