#include "core/diagnostics.hpp"

namespace vrg {

std::string format_diagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.loc.file.empty()) {
    out += d.loc.file;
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
  return out + d.message;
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
  std::string out;
  for (const Diagnostic& d : items_) out += format_diagnostic(d) + '\n';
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
