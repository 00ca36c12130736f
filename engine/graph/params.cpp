#include "graph/params.hpp"

#include <cmath>
#include <stdexcept>

#include "core/spelling.hpp"
#include "core/text.hpp"
#include "core/yaml_util.hpp"

namespace vrg::graph {

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::number: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "bool";
    case ParamType::choice: return "choice";
    case ParamType::vec2: return "[x, y]";
    case ParamType::ivec2: return "[w, h]";
  }
  return "?";
}

namespace {
std::string number_string(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::floor(v) && std::fabs(v) <= 1e15) return std::to_string(static_cast<long long>(v));
  // Huge and tiny values in exponent form: "%f" would print 1e300 with 300 digits and 1e-9 as 0.
  if (std::fabs(v) > 1e15 || std::fabs(v) < 1e-6) return short_number(v);
  std::string s = fixed(v, 6);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

std::string param_value_string(const ParamValue& v) {
  struct {
    std::string operator()(double d) const { return number_string(d); }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const Vec2& a) const { return "[" + number_string(a[0]) + ", " + number_string(a[1]) + "]"; }
  } visitor;
  return std::visit(visitor, v);
}

std::string param_range_string(const ParamSpec& s) {
  if (s.type == ParamType::choice) return join(s.choices, "|");
  if (s.type == ParamType::boolean) return "true|false";
  if (std::isinf(s.min) && std::isinf(s.max)) return "any";
  return "[" + number_string(s.min) + ", " + number_string(s.max) + "]";
}

std::string param_default_string(const ParamSpec& s) {
  return s.default_value ? param_value_string(*s.default_value) : s.default_text;
}

std::optional<ParamValue> parse_param(const ParamSpec& spec, const YAML::Node& value, const SourceLoc& loc,
                                      const std::string& pass, Diagnostics& diag) {
  const std::string what = "parameter '" + spec.name + "' of pass '" + pass + "'";
  Diagnostics local;
  auto in_range = [&](double v, const std::string& label) {
    if (v < spec.min || v > spec.max) {
      diag.error(loc, label + " = " + number_string(v) + " is outside its range " + param_range_string(spec) +
                          (spec.unit.empty() ? "" : " " + spec.unit));
      return false;
    }
    return true;
  };
  auto relocated = [&](Diagnostics& d) {
    // Scalar conversion errors carry the node's own location, which for --set values is meaningless: use `loc`.
    for (const Diagnostic& x : d.all()) diag.error(loc, x.message);
  };
  switch (spec.type) {
    case ParamType::number: {
      auto v = as_number(value, loc.file, what, local);
      if (!v) return relocated(local), std::nullopt;
      if (!in_range(*v, what)) return std::nullopt;
      return ParamValue{*v};
    }
    case ParamType::integer: {
      auto v = as_integer(value, loc.file, what, local);
      if (!v) return relocated(local), std::nullopt;
      if (!in_range(double(*v), what)) return std::nullopt;
      return ParamValue{*v};
    }
    case ParamType::boolean: {
      if (value.IsScalar() && (value.Scalar() == "true" || value.Scalar() == "false"))
        return ParamValue{value.Scalar() == "true"};
      diag.error(loc, what + " must be true or false");
      return std::nullopt;
    }
    case ParamType::choice: {
      auto s = as_string(value, loc.file, what, local);
      if (!s) return relocated(local), std::nullopt;
      for (const std::string& c : spec.choices)
        if (c == *s) return ParamValue{*s};
      diag.error(loc, what + " has no choice '" + *s + "'" + did_you_mean(*s, spec.choices) +
                          "; choices: " + join(spec.choices, ", "));
      return std::nullopt;
    }
    case ParamType::vec2:
    case ParamType::ivec2: {
      if (!value.IsSequence() || value.size() != 2) {
        diag.error(loc, what + " must be a pair " + std::string(param_type_name(spec.type)) + ", got " +
                            yaml_kind(value));
        return std::nullopt;
      }
      Vec2 out{};
      for (size_t i = 0; i < 2; ++i) {
        std::optional<double> v;
        if (spec.type == ParamType::ivec2) {
          if (auto iv = as_integer(value[i], loc.file, what, local)) v = double(*iv);
        } else {
          v = as_number(value[i], loc.file, what, local);
        }
        if (!v) return relocated(local), std::nullopt;
        if (!in_range(*v, what + (i ? " y" : " x"))) return std::nullopt;
        out[i] = *v;
      }
      return ParamValue{out};
    }
  }
  return std::nullopt;
}

const ParamValue& ParamSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter '" + name + "' was not resolved");
  return it->second;
}

double ParamSet::number(const std::string& name) const {
  const ParamValue& v = get(name);
  if (auto* i = std::get_if<long long>(&v)) return double(*i);
  return std::get<double>(v);
}
long long ParamSet::integer(const std::string& name) const { return std::get<long long>(get(name)); }
bool ParamSet::flag(const std::string& name) const { return std::get<bool>(get(name)); }
const std::string& ParamSet::choice(const std::string& name) const { return std::get<std::string>(get(name)); }
Vec2 ParamSet::vec2(const std::string& name) const { return std::get<Vec2>(get(name)); }

}  // namespace vrg::graph
