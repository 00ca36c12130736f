// How every tool ends: its command line parsed by CLI11, then its work run with what escapes it reported one way. Bad input (InputError: a graph, a profile, an image, a command line) prints its diagnostics
// and a count and exits 2; a failure of the machine (RuntimeFailure, out of memory) exits 1; anything else is an
// internal error, 1. Every message is made printable first (core/printable.hpp): paths and names come from the
// user.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/diagnostics.hpp"
#include "core/printable.hpp"

namespace vrg::tool {

// A number from lo to hi. CLI::Range alone lets "nan" through, since NaN fails both of its comparisons.
inline CLI::Validator finite_range(double lo, double hi) {
  const std::string from = CLI::detail::to_string(lo), to = CLI::detail::to_string(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
          return "must be a number from " + from + " to " + to + ", got " + text;
        return {};
      },
      "NUMBER in [" + from + " - " + to + "]");
}

// The first option of `app` or of its chosen subcommands given an empty value, which would otherwise read as the
// option left out (`--replay ""` opening a live device instead).
inline const CLI::Option* option_given_empty(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options())
    if (o->get_expected_min() > 0)
      for (const std::string& value : o->results())
        if (value.empty()) return o;
  for (const CLI::App* sub : app.get_subcommands())
    if (const CLI::Option* o = option_given_empty(*sub)) return o;
  return nullptr;
}

// Parses the command line of `tool`; an exit status when the tool is done (help shown, or a bad command line).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* tool) {
  std::string error;
  try {
    app.parse(argc, argv);
    if (const CLI::Option* o = option_given_empty(app)) error = o->get_name() + ": an empty value";
  } catch (const CLI::Success& e) {  // --help, --help-all
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    error = e.what();
  }
  if (error.empty()) return std::nullopt;
  std::fprintf(stderr, "%s: error: %s\nRun '%s --help' for usage.\n", tool, printable(error).c_str(), tool);
  return int(ExitCode::invalid_input);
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
