// The repository stands alone: every Markdown file a source, config, shader, CMake file or doc mentions must be in
// the repository, so a clone has every document its comments cite. Walks the source tree as git would see it
// (skipping build/, out/, .git and *.tmp, which .gitignore leaves out), finds each mentioned name ending in .md,
// with or without a path, and resolves it: a bare name must be some file's name in the tree; a path under docs/
// must exist at exactly that path; any other path must exist relative to the repository root or to the mentioning
// file's folder, inside the tree.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Mention {
  int line;
  std::string name;
};

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == '/';
}

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Every name ending in .md in `text`: a run of letters, digits, '_', '-', '.' and '/' just before ".md", which
// must not continue as a longer word (".mdx"). A mention after "scheme:" is a URL and is left alone; one with
// nothing before ".md" (a glob such as "*.md") names no file.
std::vector<Mention> md_mentions(const std::string& text) {
  std::vector<Mention> found;
  int line = 1;
  size_t counted = 0;
  for (size_t at = text.find(".md"); at != std::string::npos; at = text.find(".md", at + 3)) {
    if (at + 3 < text.size() && is_word_char(text[at + 3])) continue;
    size_t begin = at;
    while (begin > 0 && is_name_char(text[begin - 1])) --begin;
    if (begin == at) continue;
    if (begin > 0 && text[begin - 1] == ':') continue;
    if (begin > counted) line += int(std::count(text.begin() + long(counted), text.begin() + long(begin), '\n'));
    counted = std::max(counted, begin);
    std::string name = text.substr(begin, at + 3 - begin);
    while (name.rfind("./", 0) == 0) name.erase(0, 2);
    found.push_back({line, name});
  }
  return found;
}

// The files of the source tree as git would track them, as paths relative to the root with '/' separators.
struct Tree {
  std::set<std::string> files;
  std::set<std::string> file_names;
};

Tree scan_tree(const fs::path& root) {
  Tree t;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path rel = it->path().lexically_relative(root);
    const std::string top = rel.begin()->string(), leaf = rel.filename().string();
    if (leaf == ".git" || (it.depth() == 0 && (top == "build" || top == "out"))) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || rel.extension() == ".tmp") continue;
    t.files.insert(rel.generic_string());
    t.file_names.insert(leaf);
  }
  return t;
}

bool in_tree(const Tree& t, const fs::path& candidate) {
  const std::string p = candidate.lexically_normal().generic_string();
  return p.rfind("..", 0) != 0 && t.files.count(p) > 0;
}

// Whether the mention `name` in the file `from` (relative to the root) names a file of the tree.
bool resolves(const Tree& t, const std::string& from, const std::string& name) {
  if (name.find('/') == std::string::npos) return t.file_names.count(name) > 0;
  if (name.front() == '/') return false;  // an absolute path lies outside any clone
  if (name.rfind("docs/", 0) == 0) return t.files.count(name) > 0;
  return in_tree(t, fs::path(name)) || in_tree(t, fs::path(from).parent_path() / name);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "FILE:LINE: NAME" for every mention in `text` (the content of `from`) that the tree does not hold.
std::vector<std::string> unresolved(const Tree& t, const std::string& from, const std::string& text) {
  std::vector<std::string> missing;
  for (const Mention& m : md_mentions(text))
    if (!resolves(t, from, m.name)) missing.push_back(from + ":" + std::to_string(m.line) + ": " + m.name);
  return missing;
}

const fs::path kRoot{VRGRAPH_SOURCE_DIR};

}  // namespace

TEST_CASE("finds every Markdown name mentioned in a text, with or without a path, at its line") {
  const std::string text = "see docs/optics.md and (dof.md).\n\nthe STYLE" ".md, a ./docs/x" ".md\n"
                           "not a.mdx, not *" ".md, not https://host/a.md; ../up/y" ".md";
  const std::vector<Mention> found = md_mentions(text);
  REQUIRE(found.size() == 5);
  CHECK((found[0].line == 1 && found[0].name == "docs/optics.md"));
  CHECK((found[1].line == 1 && found[1].name == "dof.md"));
  CHECK((found[2].line == 3 && found[2].name == "STYLE" ".md"));
  CHECK((found[3].line == 3 && found[3].name == "docs/x" ".md"));
  CHECK((found[4].line == 4 && found[4].name == "../up/y" ".md"));
}

TEST_CASE("a document outside the repository, or a docs path that is not at that path, is reported") {
  const Tree t = scan_tree(kRoot);
  REQUIRE(t.files.count("docs/design.md") == 1);
  // The project-wide documents that live outside the repository are exactly what a clone lacks.
  const std::string text = "REFERENCE" ".md section 5\nPLATFORM" ".md\n(DESIGN" ".md, engine rules)\nSTYLE" ".md\n"
                           "docs/design.md design.md docs/README" ".md README.md\n"
                           "/work/shared/DESIGN" ".md ../shared/x" ".md optics.md ../../docs/dof.md\n";
  const std::vector<std::string> missing = unresolved(t, "engine/core/example.cpp", text);
  const std::vector<std::string> expected{
      "engine/core/example.cpp:1: REFERENCE" ".md",  "engine/core/example.cpp:2: PLATFORM" ".md",
      "engine/core/example.cpp:3: DESIGN" ".md",     "engine/core/example.cpp:4: STYLE" ".md",
      "engine/core/example.cpp:5: docs/README" ".md", "engine/core/example.cpp:6: /work/shared/DESIGN" ".md",
      "engine/core/example.cpp:6: ../shared/x" ".md"};
  CHECK(missing == expected);
  // Relative to the mentioning file's folder: docs/dof.md seen from docs/ itself.
  CHECK(unresolved(t, "docs/foveation.md", "[depth of field](dof.md) and ../README" ".md").empty());
}

TEST_CASE("every Markdown file mentioned in the source tree is in the repository") {
  const Tree t = scan_tree(kRoot);
  REQUIRE(t.files.count("README.md") == 1);
  std::vector<std::string> missing;
  int mentions = 0;
  for (const std::string& rel : t.files) {
    const std::string text = read_text(kRoot / rel);
    if (text.find('\0') != std::string::npos) continue;  // binary (images)
    mentions += int(md_mentions(text).size());
    for (std::string& m : unresolved(t, rel, text)) missing.push_back(std::move(m));
  }
  std::string listing;
  for (const std::string& m : missing) listing += m + "\n";
  INFO("mentions of Markdown files the repository does not contain:\n" << listing);
  CHECK(missing.empty());
  CHECK(mentions > 50);  // the walk reached the sources and docs that cite the docs
}
