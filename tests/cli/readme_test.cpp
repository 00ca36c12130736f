// Every command in README.md runs as written, and prints what the README shows. The README cannot drift.
//
// The convention (README.md states it too, in an HTML comment at its top):
//  - A ```sh block is a script: it runs as a whole in bash and must exit 0. Its output is not compared.
//  - A ``` block whose first line starts with "$ " shows commands and their output: each "$ " line (with its "\"
//    continuation lines) is a command, run in bash, and the lines up to the next "$ " line are what it prints,
//    stdout and stderr together. They must match the whole output, line by line, with runs of spaces compared as
//    one space, and these marks:
//      - a line "..." stands for any number of lines, a "..." inside a line for any text;
//      - "# (the end)" after the command: the lines shown are the last ones it prints;
//      - "# (columns abridged)": a reminder that "..." inside lines leaves out columns;
//      - "# (exit status N)": the command must exit with N instead of 0;
//      - from a table header that names a time ("ms" or "median") to the end of the block, a number with a decimal
//        point stands for any such number: timings differ from run to run.
//  - Commands run in order, in one temporary folder that holds a copy of configs/ and whatever earlier commands
//    wrote, with the tools on PATH and VRGRAPH_CONFIG_DIR naming that copy (so paths print as they do in a
//    checkout). Whatever a command needs, the README itself must create first.
//  - Exempt: the Quick start's `./run.sh demo` and `./run.sh test` (this test is itself run by `./run.sh test`).
#include <catch2/catch.hpp>

#include <chrono>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "run_tool.hpp"

namespace fs = std::filesystem;
using namespace vrg::test;

namespace {

struct Step {
  int line = 0;               // in README.md
  bool script = false;        // a ```sh block (true) or one "$ " command
  std::string code;           // the script, or the command as written
  std::vector<std::string> expected;
  int exit_status = 0;
  bool tail = false;          // "(the end)"
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// The marks in the shell comment after a command: "# (the end)", "# (exit status 2)".
void read_marks(Step& s) {
  const size_t hash = s.code.find(" # (");
  if (hash == std::string::npos) return;
  const std::string marks = s.code.substr(hash);
  s.tail = marks.find("(the end)") != std::string::npos;
  if (const size_t e = marks.find("(exit status "); e != std::string::npos) s.exit_status = std::atoi(marks.c_str() + e + 13);
}

std::vector<Step> readme_steps(const std::string& text) {
  const std::vector<std::string> lines = lines_of(text);
  std::vector<Step> steps;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!starts_with(lines[i], "```")) continue;
    const std::string lang = lines[i].substr(3);
    size_t end = i + 1;
    while (end < lines.size() && !starts_with(lines[end], "```")) ++end;
    if (lang == "sh") {
      Step s{int(i + 2), true};
      for (size_t k = i + 1; k < end; ++k) s.code += lines[k] + "\n";
      steps.push_back(s);
    } else if (lang.empty() && i + 1 < end && starts_with(lines[i + 1], "$ ")) {
      for (size_t k = i + 1; k < end;) {
        Step s{int(k + 1), false, lines[k].substr(2)};
        while (!s.code.empty() && s.code.back() == '\\' && k + 1 < end) s.code += "\n" + lines[++k];
        read_marks(s);
        for (++k; k < end && !starts_with(lines[k], "$ "); ++k) s.expected.push_back(lines[k]);
        steps.push_back(s);
      }
    }
    i = end;
  }
  return steps;
}

std::string squeezed(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '\t') {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The length of a decimal number ("-12.5") starting at s[i], or 0.
size_t decimal_at(const std::string& s, size_t i) {
  size_t k = i + (i < s.size() && s[i] == '-');
  const size_t digits = k;
  while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
  if (k == digits || k + 1 >= s.size() || s[k] != '.' || !std::isdigit(static_cast<unsigned char>(s[k + 1]))) return 0;
  for (++k; k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]));) ++k;
  return k - i;
}

// Whether out[j..] matches shown[i..]: "..." is any text, and in a timing table a decimal number is any decimal number.
bool line_matches(const std::string& shown, size_t i, const std::string& out, size_t j, bool timings) {
  if (i == shown.size()) return j == out.size();
  if (shown.compare(i, 3, "...") == 0) {
    for (size_t k = j; k <= out.size(); ++k)
      if (line_matches(shown, i + 3, out, k, timings)) return true;
    return false;
  }
  if (const size_t a = timings ? decimal_at(shown, i) : 0) {
    const size_t b = decimal_at(out, j);
    return b > 0 && line_matches(shown, i + a, out, j + b, timings);
  }
  return j < out.size() && shown[i] == out[j] && line_matches(shown, i + 1, out, j + 1, timings);
}

bool names_a_time(const std::string& line) {
  std::stringstream ss(line);
  for (std::string word; ss >> word;)
    if (word == "ms" || word == "median") return true;
  return false;
}

// Whole-output match of the shown lines, a "..." line standing for any number of lines.
bool matches(const std::vector<std::string>& shown, const std::vector<std::string>& out) {
  std::vector<std::string> s, o;
  std::vector<bool> timings;
  bool in_table = false;
  for (const std::string& l : shown) {
    s.push_back(squeezed(l));
    in_table = in_table || names_a_time(l);
    timings.push_back(in_table);
  }
  for (const std::string& l : out) o.push_back(squeezed(l));
  // m[i][j]: s[i..] matches o[j..]
  std::vector<std::vector<char>> m(s.size() + 1, std::vector<char>(o.size() + 1, 0));
  m[s.size()][o.size()] = 1;
  for (size_t i = s.size(); i-- > 0;)
    for (size_t j = o.size() + 1; j-- > 0;) {
      if (s[i] == "...") m[i][j] = m[i + 1][j] || (j < o.size() && m[i][j + 1]);
      else m[i][j] = j < o.size() && m[i + 1][j + 1] && line_matches(s[i], 0, o[j], 0, timings[i]);
    }
  return m[0][0];
}

}  // namespace

TEST_CASE("every command in the README runs as written and prints what the README shows") {
  const std::vector<Step> steps = readme_steps(read_text(src("README.md")));
  REQUIRE(steps.size() > 5);
  const fs::path dir = temp_dir("readme");
  fs::copy(src("configs"), dir / "configs", fs::copy_options::recursive);
  const std::string env = "cd '" + dir.string() + "' && export PATH='" + fs::path(VRGRAPH_EXE).parent_path().string() +
                          "':\"$PATH\" VRGRAPH_CONFIG_DIR='" + (dir / "configs").string() + "'\n";
  int run = 0;
  double total_s = 0;
  for (const Step& s : steps) {
    if (starts_with(s.code, "./run.sh")) continue;  // the Quick start: this test is itself run by ./run.sh test
    const fs::path script = dir / ".step.sh";
    write_text(script, env + (s.script ? "set -e\n" : "") + s.code + "\n");
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run_tool("bash", "'" + script.string() + "'");
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total_s += secs;
    std::fprintf(stderr, "README.md:%d: %.2f s: %s\n", s.line, secs, s.code.substr(0, s.code.find('\n')).c_str());
    INFO("README.md:" << s.line << ": " << s.code << "\nprinted:\n" << r.out);
    CHECK(r.status == s.exit_status);
    if (!s.script) {
      std::vector<std::string> shown = s.expected;
      if (s.tail) shown.insert(shown.begin(), "...");
      CHECK(matches(shown, lines_of(r.out)));
    }
    ++run;
  }
  std::fprintf(stderr, "README.md: %d steps in %.1f s\n", run, total_s);
  CHECK(run > 5);
}

TEST_CASE("the README test's matcher honours its marks and fails on a difference") {
  CHECK(matches({"a", "...", "d"}, {"a", "b", "c", "d"}));
  CHECK(matches({"a", "...", "b"}, {"a", "b"}));
  CHECK_FALSE(matches({"a", "d"}, {"a", "b", "d"}));
  CHECK_FALSE(matches({"a"}, {"a", "b"}));  // the whole output, unless "..." says otherwise
  CHECK(matches({"x  y ... z"}, {"x y 1 2 3   z"}));
  CHECK(matches({"pass type ms", "blur gaussian 65.889 (wall)"}, {"pass  type  ms", "blur  gaussian  1.5 (wall)"}));
  CHECK_FALSE(matches({"pass type ms", "blur gaussian 65.889 (wall)"}, {"pass type ms", "blur copy 1.5 (wall)"}));
  CHECK_FALSE(matches({"size 597.73 mm"}, {"size 597.74 mm"}));  // no timing table: every digit counts
  CHECK_FALSE(matches({"pass type ms", "pixels 2073600"}, {"pass type ms", "pixels 2073601"}));
}
