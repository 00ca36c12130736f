// `--set display.KEY=VALUE`: written into the profile's YAML before validation, so overrides and files share one
// set of checks (docs/design.md, command-line contract).
#include "core/spelling.hpp"
#include "core/text.hpp"
#include "optics/profile_detail.hpp"

namespace vrg::optics::detail {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const std::string& x : v)
    if (x == s) return true;
  return false;
}

void unknown(const SourceLoc& loc, const std::string& what, const std::string& key,
             const std::vector<std::string>& keys, Diagnostics& diag) {
  diag.error(loc, "unknown " + what + " '" + key + "'" + did_you_mean(key, keys) + "; expected one of: " +
                      join(keys, ", "));
}

}  // namespace

void apply_profile_overrides(YAML::Node& root, const std::vector<ProfileOverride>& overrides, OverrideLocs& where,
                             Diagnostics& diag) {
  // The kind first: it decides which keys the other overrides may name.
  for (const ProfileOverride& o : overrides)
    if (o.key == "kind") {
      root["kind"] = o.value;
      where["kind"] = o.loc;
    }
  const YAML::Node kind_node = root["kind"];
  const std::optional<DisplayKind> kind =
      kind_node.IsScalar() ? parse_kind(kind_node.Scalar()) : std::optional<DisplayKind>{};
  const std::vector<std::string> keys = profile_keys(kind);
  for (const ProfileOverride& o : overrides) {
    if (o.key == "kind") continue;
    const size_t dot = o.key.find('.');
    const std::string head = o.key.substr(0, dot);
    if (!contains(keys, head)) {
      unknown(o.loc, "display profile field", head, keys, diag);
      continue;
    }
    if (dot == std::string::npos) {
      root[head] = o.value;
      where[head] = o.loc;
      continue;
    }
    const std::string field = o.key.substr(dot + 1);
    if (head != "distortion") {
      diag.error(o.loc, "display profile field '" + head + "' has no sub-fields: use --set display." + head + "=VALUE");
      continue;
    }
    if (!contains(distortion_keys(), field)) {
      unknown(o.loc, "distortion field", field, distortion_keys(), diag);
      continue;
    }
    YAML::Node d = root["distortion"];
    if (d.IsDefined() && !d.IsNull() && !d.IsMap()) {
      diag.error(o.loc, "cannot set distortion." + field + ": the profile's 'distortion' is not a mapping");
      continue;
    }
    if (!d.IsMap()) root["distortion"] = YAML::Node(YAML::NodeType::Map);
    root["distortion"][field] = o.value;
    where["distortion." + field] = o.loc;
  }
}

}  // namespace vrg::optics::detail
