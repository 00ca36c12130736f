#include "graph/loader.hpp"

#include <set>

#include "core/spelling.hpp"
#include "core/text.hpp"
#include "core/yaml_util.hpp"
#include "graph/limits.hpp"
#include "graph/names.hpp"

namespace vrg::graph {
namespace {

struct Reader {
  const std::string& file;
  Diagnostics& diag;

  SourceLoc loc(const YAML::Node& n) const { return loc_of(n, file); }

  std::optional<Format> format(const YAML::Node& n, const std::string& what) {
    auto name = as_string(n, file, what, diag);
    if (!name) return std::nullopt;
    if (auto f = parse_format(*name)) return f;
    diag.error(loc(n), "unknown format '" + *name + "' for " + what + did_you_mean(*name, format_names()) +
                           "; formats: " + join(format_names(), ", "));
    return std::nullopt;
  }

  std::optional<Extent> fixed_size(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() != 2) {
      diag.error(loc(n), what + " must be [width, height], got " + yaml_kind(n));
      return std::nullopt;
    }
    auto w = as_integer(n[0], file, what + " width", diag);
    auto h = as_integer(n[1], file, what + " height", diag);
    if (!w || !h) return std::nullopt;
    bool ok = true;
    for (auto [v, node, axis] : {std::tuple{*w, n[0], "width"}, std::tuple{*h, n[1], "height"}}) {
      if (v < 1 || v > int64_t(kMaxImageDimension)) {
        diag.error(loc(node), what + " " + axis + " " + std::to_string(v) + " is outside 1.." +
                                  std::to_string(kMaxImageDimension) + " px");
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    return Extent{uint32_t(*w), uint32_t(*h)};
  }

  void inputs(const YAML::Node& n, GraphDesc& g) {
    auto add = [&](const YAML::Node& key, const YAML::Node* value) {
      InputDesc in;
      in.name = key.Scalar();
      in.loc = loc(key);
      check_name(in.name, in.loc, "input name", diag);
      if (value && !value->IsNull()) {
        // A yaml-cpp Node assigned to aliases the node it refers to, so pick the channels node without assigning.
        if (value->IsMap()) {
          check_keys(*value, {"channels", "format", "size"}, file, "input '" + in.name + "'", diag);
          if ((*value)["format"]) in.format = format((*value)["format"], "input '" + in.name + "' format");
          if ((*value)["size"]) in.size = fixed_size((*value)["size"], "input '" + in.name + "' size");
        }
        const YAML::Node channels = value->IsMap() ? (*value)["channels"] : *value;
        if (channels) {
          auto c = as_string(channels, file, "input '" + in.name + "' channels", diag);
          if (c && *c == "z") in.channels = InputChannels::z;
          else if (c && *c != "rgba")
            diag.error(loc(channels), "input '" + in.name + "' binds 'rgba' or 'z' channels, got '" + *c + "'" +
                                          did_you_mean(*c, {"rgba", "z"}));
        }
      }
      for (const InputDesc& other : g.inputs)
        if (other.name == in.name) {
          diag.error(in.loc, "input '" + in.name + "' is declared twice (first at line " + std::to_string(other.loc.line) + ")");
          break;  // once, naming the first: n copies give n - 1 errors, not n²/2
        }
      g.inputs.push_back(in);
    };
    if (!within_limit(n, "inputs", kMaxDeclared)) return;
    if (n.IsSequence()) {
      for (const YAML::Node& item : n) {
        if (item.IsScalar()) add(item, nullptr);
        else diag.error(loc(item), "each entry of 'inputs' must be a name, got " + yaml_kind(item));
      }
    } else if (n.IsMap()) {
      for (const auto& kv : n) add(kv.first, &kv.second);
    } else if (!n.IsNull()) {
      diag.error(loc(n), "'inputs' must be a list of names or a mapping NAME: rgba|z, got " + yaml_kind(n));
    }
  }

  void resources(const YAML::Node& n, GraphDesc& g) {
    if (n.IsNull()) return;
    if (!n.IsMap()) {
      diag.error(loc(n), "'resources' must be a mapping NAME: {format, size}, got " + yaml_kind(n));
      return;
    }
    if (!within_limit(n, "resources", kMaxDeclared)) return;
    for (const auto& kv : n) {
      ResourceDesc r;
      r.name = kv.first.Scalar();
      r.loc = loc(kv.first);
      check_name(r.name, r.loc, "resource name", diag);
      const YAML::Node& v = kv.second;
      if (v.IsMap()) {
        check_keys(v, {"format", "size"}, file, "resource '" + r.name + "'", diag);
        if (v["format"]) {
          r.format = format(v["format"], "resource '" + r.name + "' format");
          r.format_loc = loc(v["format"]);
        }
        if (v["size"]) r.size = parse_size(v["size"], file, diag);
      } else if (!v.IsNull()) {
        diag.error(loc(v), "resource '" + r.name + "' must be a mapping {format, size}, got " + yaml_kind(v));
      }
      for (const ResourceDesc& other : g.resources)
        if (other.name == r.name) {
          diag.error(r.loc, "resource '" + r.name + "' is declared twice (first at line " + std::to_string(other.loc.line) + ")");
          break;
        }
      g.resources.push_back(r);
    }
  }

  void bindings(const YAML::Node& n, const std::string& pass, const char* dir, std::vector<SlotBinding>& out) {
    if (!n || n.IsNull()) return;
    if (!n.IsMap()) {
      diag.error(loc(n), std::string("'") + dir + "' of pass '" + pass + "' must be a mapping SLOT: RESOURCE, got " +
                             yaml_kind(n));
      return;
    }
    if (!within_limit(n, std::string("bindings in '") + dir + "' of pass '" + pass + "'", kMaxPassEntries)) return;
    std::set<std::string> seen;
    for (const auto& kv : n) {
      SlotBinding b{kv.first.Scalar(), loc(kv.first), {}, loc(kv.second)};
      if (!seen.insert(b.slot).second) diag.error(b.slot_loc, "slot '" + b.slot + "' is bound twice in pass '" + pass + "'");
      if (auto r = as_string(kv.second, file, "slot '" + b.slot + "' of pass '" + pass + "'", diag)) {
        b.resource = *r;
        if (check_name(b.resource, b.resource_loc, "resource name", diag)) out.push_back(b);
      }
    }
  }

  void passes(const YAML::Node& n, GraphDesc& g) {
    if (!n.IsSequence()) {
      diag.error(loc(n), "'passes' must be a list of passes, got " + yaml_kind(n));
      return;
    }
    if (!within_limit(n, "passes", kMaxPasses)) return;
    int order = 0;
    for (const YAML::Node& item : n) {
      if (!item.IsMap()) {
        diag.error(loc(item), "each pass must be a mapping {name, type, in, out, params}, got " + yaml_kind(item));
        continue;
      }
      PassDesc p;
      p.loc = loc(item);
      p.file_order = order++;
      check_keys(item, {"name", "type", "in", "out", "params"}, file, "a pass", diag);
      if (!item["name"]) diag.error(p.loc, "pass has no 'name'");
      else if (auto s = as_string(item["name"], file, "pass name", diag)) {
        p.name = *s;
        if (check_name(p.name, loc(item["name"]), "pass name", diag) && (p.name == "display" || p.name == "scene"))
          diag.error(loc(item["name"]), "pass name '" + p.name + "' is reserved: --set " + p.name +
                                            ".KEY sets the " + (p.name == "display" ? "display profile" : "scene") +
                                            ", so no pass of that name could be set");
      }
      if (!item["type"]) diag.error(p.loc, "pass '" + p.name + "' has no 'type'");
      else if (auto s = as_string(item["type"], file, "pass type", diag)) {
        p.type = *s;
        p.type_loc = loc(item["type"]);
      }
      bindings(item["in"], p.name, "in", p.in);
      bindings(item["out"], p.name, "out", p.out);
      if (const YAML::Node params = item["params"]; params && !params.IsNull()) {
        if (!params.IsMap()) {
          diag.error(loc(params), "'params' of pass '" + p.name + "' must be a mapping");
        } else if (within_limit(params, "parameters in pass '" + p.name + "'", kMaxPassEntries)) {
          std::set<std::string> seen;
          for (const auto& kv : params) {
            if (!seen.insert(kv.first.Scalar()).second)
              diag.error(loc(kv.first), "parameter '" + kv.first.Scalar() + "' is given twice in pass '" + p.name + "'");
            p.params.push_back({kv.first.Scalar(), loc(kv.first), kv.second, loc(kv.second)});
          }
        }
      }
      if (!p.name.empty())
        for (const PassDesc& other : g.passes)
          if (other.name == p.name) {
            diag.error(p.loc, "pass name '" + p.name + "' is used twice (first at line " +
                                  std::to_string(other.loc.line) + ")");
            break;
          }
      g.passes.push_back(std::move(p));
    }
  }

  void outputs(const YAML::Node& n, GraphDesc& g) {
    if (!n.IsSequence()) {
      diag.error(loc(n), "'outputs' must be a list of resource names, got " + yaml_kind(n));
      return;
    }
    if (!within_limit(n, "outputs", kMaxDeclared)) return;
    for (const YAML::Node& item : n)
      if (auto s = as_string(item, file, "an output", diag); s && check_name(*s, loc(item), "output name", diag))
        g.outputs.push_back({*s, loc(item)});
  }

  // Every list the user writes has a limit, so a generated or hostile file cannot make the compiler's work unbounded.
  bool within_limit(const YAML::Node& n, const std::string& what, size_t limit) {
    if (n.size() <= limit) return true;
    diag.error(loc(n), "the graph has " + std::to_string(n.size()) + " " + what + "; at most " +
                           std::to_string(limit) + " are allowed");
    return false;
  }
};

}  // namespace

std::optional<SizeExpr> parse_size(const YAML::Node& n, const std::string& file, Diagnostics& diag) {
  Reader r{file, diag};
  SizeExpr s;
  s.loc = r.loc(n);
  if (n.IsScalar() && n.Scalar() == "display") {
    s.kind = SizeExpr::Kind::display;
    return s;
  }
  if (n.IsSequence()) {
    auto e = r.fixed_size(n, "size");
    if (!e) return std::nullopt;
    s.fixed = *e;
    return s;
  }
  if (n.IsMap()) {
    check_keys(n, {"like", "scale"}, file, "a size", diag);
    if (!n["like"]) {
      diag.error(s.loc, "a relative size needs 'like: RESOURCE'");
      return std::nullopt;
    }
    auto like = as_string(n["like"], file, "size 'like'", diag);
    if (!like) return std::nullopt;
    s.kind = SizeExpr::Kind::like;
    s.like = *like;
    if (const YAML::Node sc = n["scale"]) {
      std::optional<double> sx, sy;
      if (sc.IsSequence() && sc.size() == 2) {
        sx = as_number(sc[0], file, "size scale x", diag);
        sy = as_number(sc[1], file, "size scale y", diag);
      } else {
        sx = sy = as_number(sc, file, "size scale", diag);
      }
      if (!sx || !sy) return std::nullopt;
      if (*sx <= 0 || *sy <= 0 || *sx > 64 || *sy > 64) {
        diag.error(r.loc(sc), "size scale must be in (0, 64], got " + short_number(*sx) + ", " + short_number(*sy));
        return std::nullopt;
      }
      s.scale_x = *sx;
      s.scale_y = *sy;
    }
    return s;
  }
  diag.error(s.loc, "size must be [width, height], 'display' or {like: RESOURCE, scale: S}, got " + yaml_kind(n));
  return std::nullopt;
}

std::string size_expr_string(const SizeExpr& s) {
  switch (s.kind) {
    case SizeExpr::Kind::fixed: return extent_string(s.fixed);
    case SizeExpr::Kind::display: return "display";
    case SizeExpr::Kind::like:
      if (s.scale_x == s.scale_y) return "like " + s.like + " x" + fixed(s.scale_x, 3);
      return "like " + s.like + " x[" + fixed(s.scale_x, 3) + ", " + fixed(s.scale_y, 3) + "]";
  }
  return {};
}

GraphDesc parse_graph(const std::string& text, const std::string& file, Diagnostics& diag) {
  GraphDesc g;
  g.path = file;
  const YAML::Node root = parse_yaml(text, file, diag);
  if (diag.has_errors()) return g;
  if (!root.IsMap()) {
    diag.error({file, 1, 1}, "a graph must be a YAML mapping with keys vrgraph, passes and outputs, got " +
                                 yaml_kind(root));
    return g;
  }
  Reader r{file, diag};
  check_keys(root, {"vrgraph", "display", "scene", "inputs", "resources", "passes", "outputs"}, file, "the graph",
             diag);
  if (!root["vrgraph"]) {
    diag.error({file, 1, 1}, "missing 'vrgraph: 1' (the schema version)");
  } else if (auto v = as_integer(root["vrgraph"], file, "'vrgraph' (schema version)", diag)) {
    g.version = int(*v);
    if (*v != kSchemaVersion)
      diag.error(r.loc(root["vrgraph"]), "unsupported schema version " + std::to_string(*v) + "; this vrgraph reads " +
                                             std::to_string(kSchemaVersion));
  }
  if (const YAML::Node d = root["display"])
    if (auto s = as_string(d, file, "'display' (a profile name or path)", diag)) g.display = NamedRef{*s, r.loc(d)};
  if (const YAML::Node s = root["scene"]) {
    g.scene = s;
    g.scene_loc = r.loc(s);
  }
  if (const YAML::Node in = root["inputs"]) r.inputs(in, g);
  if (const YAML::Node res = root["resources"]) r.resources(res, g);
  if (const YAML::Node p = root["passes"]) r.passes(p, g);
  else diag.error({file, 1, 1}, "the graph has no 'passes'");
  if (const YAML::Node o = root["outputs"]) r.outputs(o, g);
  else diag.error({file, 1, 1}, "the graph has no 'outputs' (the images it produces; nothing would run)");
  return g;
}

GraphDesc load_graph_file(const std::string& path, Diagnostics& diag) {
  if (auto text = read_text_file(path, diag)) return parse_graph(*text, path, diag);
  GraphDesc g;
  g.path = path;
  return g;
}

}  // namespace vrg::graph
