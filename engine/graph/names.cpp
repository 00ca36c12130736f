#include "graph/names.hpp"

#include "graph/limits.hpp"

namespace vrg::graph {
namespace {

bool allowed(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

}  // namespace

std::string name_problem(std::string_view name) {
  if (name.empty()) return "is empty";
  for (char c : name) {
    if (c == '.')
      return "contains '.', which is reserved for the images a pass makes itself (PASS.NAME), and which --set "
             "PASS.PARAM could not address";
    if (c == ':') return "contains ':', which is reserved for the resources and passes vrgraph inserts (NAME:WHAT)";
    if (!allowed(c)) {
      const std::string shown = c >= 0x20 && c < 0x7f ? "'" + std::string(1, c) + "'" : "a byte that is not printable ASCII";
      return "contains " + shown + "; names are letters, digits, '_' and '-'";
    }
  }
  if (name.size() > kMaxNameLength)
    return "is " + std::to_string(name.size()) + " characters long; names have at most " +
           std::to_string(kMaxNameLength);
  return {};
}

bool check_name(const std::string& name, const SourceLoc& loc, const std::string& what, Diagnostics& diag) {
  const std::string problem = name_problem(name);
  if (problem.empty()) return true;
  diag.error(loc, name.empty() ? what + " is empty" : what + " '" + name + "' " + problem);
  return false;
}

}  // namespace vrg::graph
