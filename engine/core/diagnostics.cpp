#include "core/diagnostics.hpp"

#include <algorithm>

#include "core/printable.hpp"

namespace vrg {

// Files, names and values in a message come from the user: printable() escapes terminal controls and bytes that
// are not UTF-8, so a diagnostic cannot drive the terminal it is printed on, and always ends its line.
std::string format_diagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.loc.file.empty()) {
    out += printable(d.loc.file);
    if (d.loc.line > 0) {
      out += ':' + std::to_string(d.loc.line);
      if (d.loc.col > 0) out += ':' + std::to_string(d.loc.col);
    }
    out += ": ";
  }
  switch (d.severity) {
    case Severity::error: out += "error: "; break;
    case Severity::warning: out += "warning: "; break;
    case Severity::note: out += "note: "; break;
  }
  return out + printable(d.message);
}

void Diagnostics::error(SourceLoc loc, std::string message) {
  items_.push_back({Severity::error, std::move(loc), std::move(message)});
  ++errors_;
}

void Diagnostics::warning(SourceLoc loc, std::string message) {
  items_.push_back({Severity::warning, std::move(loc), std::move(message)});
}

void Diagnostics::note(SourceLoc loc, std::string message) {
  items_.push_back({Severity::note, std::move(loc), std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) items_.push_back(d);
  errors_ += other.errors_;
}

std::string Diagnostics::format() const {
  // In reading order: by file (in order of first report), then line and column; reports without a line keep
  // their place at the top of their file.
  std::vector<std::string> files;
  for (const Diagnostic& d : items_)
    if (std::find(files.begin(), files.end(), d.loc.file) == files.end()) files.push_back(d.loc.file);
  std::vector<Diagnostic> sorted = items_;
  auto file_rank = [&](const Diagnostic& d) { return std::find(files.begin(), files.end(), d.loc.file) - files.begin(); };
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    if (file_rank(a) != file_rank(b)) return file_rank(a) < file_rank(b);
    if (a.loc.line != b.loc.line) return a.loc.line < b.loc.line;
    return a.loc.col < b.loc.col;
  });
  std::string out;
  for (const Diagnostic& d : sorted) out += format_diagnostic(d) + '\n';
  return out;
}

static std::string first_message(const Diagnostics& d) {
  return d.all().empty() ? std::string("invalid input") : format_diagnostic(d.all().front());
}

InputError::InputError(Diagnostics d) : std::runtime_error(first_message(d)), diagnostics_(std::move(d)) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {
  diagnostics_.error({}, message);
}

}  // namespace vrg
