// Errors with source locations. Every problem the user can cause is reported through here, collected (never thrown
// one by one) and printed as `FILE:LINE:COL: error: MESSAGE`, so a file with five mistakes shows five errors.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace vrg {

// Exit statuses of every tool (docs/design.md, exit status).
enum class ExitCode : int { ok = 0, runtime_failure = 1, invalid_input = 2 };

struct SourceLoc {
  std::string file;  // a path, or a pseudo-file such as "--set" or "<command line>"
  int line = 0;      // 1-based; 0 means "the whole file"
  int col = 0;       // 1-based; 0 means "the whole line"
};

enum class Severity { error, warning, note };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLoc loc;
  std::string message;
};

std::string format_diagnostic(const Diagnostic& d);

class Diagnostics {
 public:
  void error(SourceLoc loc, std::string message);
  void warning(SourceLoc loc, std::string message);
  void note(SourceLoc loc, std::string message);
  void append(const Diagnostics& other);

  bool has_errors() const { return errors_ > 0; }
  int error_count() const { return errors_; }
  const std::vector<Diagnostic>& all() const { return items_; }
  // One line per diagnostic, in the order they were reported.
  std::string format() const;

 private:
  std::vector<Diagnostic> items_;
  int errors_ = 0;
};

// Invalid input (usage, graph, profile, input file): exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics d);
  explicit InputError(const std::string& message);
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Failure at run time (device lost, out of memory, I/O): exit status 1.
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vrg
