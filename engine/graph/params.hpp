// Typed pass parameters: the schema entry (name, type, unit, range, default, description) and the resolved values.
// The schema drives validation, `vrgraph passes`, `--set` overrides and docs/passes.md.
#pragma once

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"

namespace vrg::graph {

enum class ParamType { number, integer, boolean, choice, vec2, ivec2 };
std::string_view param_type_name(ParamType t);

using Vec2 = std::array<double, 2>;
using ParamValue = std::variant<double, long long, bool, std::string, Vec2>;
std::string param_value_string(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::number;
  std::string unit;  // "px", "mm", "deg", "" for unitless
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::optional<ParamValue> default_value;  // empty: derived by the pass (see default_text)
  std::string default_text;                 // how a derived default is computed, e.g. "ceil(3·sigma)"
  std::string description;
  std::vector<std::string> choices;  // for ParamType::choice
};

std::string param_range_string(const ParamSpec& s);    // "[0, 64]", "checkerboard|grid", ...
std::string param_default_string(const ParamSpec& s);  // the default, or the default_text

// Converts and range-checks one value; reports against its location.
std::optional<ParamValue> parse_param(const ParamSpec& spec, const YAML::Node& value, const SourceLoc& loc,
                                      const std::string& pass, Diagnostics& diag);

// A pass's resolved parameters: given values plus defaults. Derived defaults stay absent.
class ParamSet {
 public:
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double number(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  const std::string& choice(const std::string& name) const;
  Vec2 vec2(const std::string& name) const;
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& get(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
};

}  // namespace vrg::graph
