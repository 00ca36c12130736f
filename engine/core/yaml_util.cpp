#include "core/yaml_util.hpp"

#include <cerrno>
#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "core/read_file.hpp"
#include "core/spelling.hpp"
#include "core/text.hpp"

namespace vrg {

SourceLoc loc_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

namespace {

// Where each document of a stream starts: the mark of its first event.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& m) override { open(m); }
  void OnDocumentEnd() override { in_document_ = false; }
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { open(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { open(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { open(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(m);
  }
  void OnMapEnd() override {}

 private:
  void open(const YAML::Mark& m) {
    if (!in_document_) starts.push_back(m);
    in_document_ = true;
  }
  bool in_document_ = false;
};

}  // namespace

// YAML::Load reads the first document and silently drops the rest, which the user meant to be read; YAML::LoadAll
// would report it, but yaml-cpp 0.7 loops there forever, allocating, on a stray ',' (jbeder/yaml-cpp#1040, fixed
// upstream by #1319). So: at most two documents' events, and a second one that starts where the first did is
// text the parser cannot read at all.
RestOfStream rest_of_stream(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts d;
  if (!parser.HandleNextDocument(d) || !parser.HandleNextDocument(d) || d.starts.size() < 2) return {};
  if (d.starts[1].pos <= d.starts[0].pos) return {RestOfStream::Kind::unreadable, d.starts[0], d.starts[0]};
  return {RestOfStream::Kind::document, d.starts[1], d.starts[0]};
}

YAML::Node parse_yaml(const std::string& text, const std::string& file, Diagnostics& diag) {
  try {
    YAML::Node root = YAML::Load(text);
    const RestOfStream rest = rest_of_stream(text);
    const SourceLoc at{file, rest.mark.line + 1, rest.mark.column + 1};
    if (rest.kind == RestOfStream::Kind::document) {
      diag.error(at, "a second YAML document (after '---'); the file must hold one, the one starting at line " +
                         std::to_string(rest.first.line + 1));
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (rest.kind == RestOfStream::Kind::unreadable) {
      const size_t pos = size_t(rest.mark.pos);
      diag.error(at, "YAML syntax: unexpected '" + (pos < text.size() ? text.substr(pos, 1) : std::string()) + "'");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    return root;
  } catch (const YAML::ParserException& e) {
    diag.error({file, e.mark.line + 1, e.mark.column + 1}, "YAML syntax: " + e.msg);
  } catch (const YAML::Exception& e) {
    diag.error({file, 0, 0}, std::string("YAML: ") + e.what());
  } catch (const std::bad_alloc&) {  // a node tree takes some 30 times the text's size
    throw RuntimeFailure("out of memory reading " + file + " (" + human_bytes(text.size()) + " of YAML)");
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::optional<std::string> read_text_file(const std::string& path, Diagnostics& diag, size_t max_bytes) {
  std::string why;
  if (auto text = read_regular_file(path, max_bytes, why)) return text;
  diag.error({path, 0, 0}, "cannot read file: " + why);
  return std::nullopt;
}

YAML::Node load_yaml_file(const std::string& path, Diagnostics& diag) {
  if (auto text = read_text_file(path, diag)) return parse_yaml(*text, path, diag);
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string yaml_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing";
    default: return "nothing";
  }
}

void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& file,
                const std::string& what, Diagnostics& diag) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    const SourceLoc loc = loc_of(kv.first, file);
    if (!seen.insert(key).second) {
      diag.error(loc, "duplicate key '" + key + "' in " + what);
      continue;
    }
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (!known)
      diag.error(loc, "unknown key '" + key + "' in " + what + did_you_mean(key, allowed) +
                          "; expected one of: " + [&] {
                            std::string s;
                            for (size_t i = 0; i < allowed.size(); ++i) s += (i ? ", " : "") + allowed[i];
                            return s;
                          }());
  }
}

std::optional<std::string> as_string(const YAML::Node& n, const std::string& file, const std::string& what,
                                     Diagnostics& diag) {
  if (!n.IsScalar()) {
    diag.error(loc_of(n, file), what + " must be a name, got " + yaml_kind(n));
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<double> as_number(const YAML::Node& n, const std::string& file, const std::string& what,
                                Diagnostics& diag) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    // ERANGE also flags an underflow to a subnormal or zero (5e-324), which is a finite number all the same.
    const bool in_range = errno == 0 || (errno == ERANGE && std::fabs(v) < 1.0);
    if (!s.empty() && end == s.c_str() + s.size() && in_range && std::isfinite(v)) return v;
    diag.error(loc_of(n, file), what + " must be a finite number, got '" + s + "'");
    return std::nullopt;
  }
  diag.error(loc_of(n, file), what + " must be a number, got " + yaml_kind(n));
  return std::nullopt;
}

std::optional<long long> as_integer(const YAML::Node& n, const std::string& file, const std::string& what,
                                    Diagnostics& diag) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (!s.empty() && end == s.c_str() + s.size() && errno == 0) return v;
    diag.error(loc_of(n, file), what + " must be a whole number, got '" + s + "'");
    return std::nullopt;
  }
  diag.error(loc_of(n, file), what + " must be a whole number, got " + yaml_kind(n));
  return std::nullopt;
}

YAML::Node parse_yaml_value(const std::string& text, const SourceLoc& loc, Diagnostics& diag) {
  try {
    YAML::Node n = YAML::Load(text);
    if (rest_of_stream(text).kind == RestOfStream::Kind::document) {
      diag.error(loc, "the value holds a second YAML document (after '---'); give one value");
      return YAML::Node(text);
    }
    if (n.IsNull() && !text.empty() && text != "~" && text != "null") return YAML::Node(text);
    return n;
  } catch (const YAML::Exception&) {
    return YAML::Node(text);  // not YAML: keep the raw text, the schema check will say what is wrong
  }
}

YAML::Node parse_yaml_value(const std::string& text) {
  Diagnostics ignored;
  return parse_yaml_value(text, {}, ignored);
}

}  // namespace vrg
