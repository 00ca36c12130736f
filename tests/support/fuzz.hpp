// Random and mutated inputs for the fuzz tests (tests/unit/fuzz_*_test.cpp). Each test runs
// VRGRAPH_FUZZ_CASES cases (the CI run uses the small default); docs/reliability.md has the figures of a run of
// 100,000 cases under the asan preset. Every case is derived from the test's seed and its index, so a failure names
// the case and `VRGRAPH_FUZZ_FIRST=N VRGRAPH_FUZZ_CASES=1 VRGRAPH_FUZZ_SHOW=1` replays and prints it.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace vrg::test::fuzz {

inline size_t env_count(const char* name, size_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? size_t(std::strtoull(v, nullptr, 10)) : fallback;
}

// The cases to run: [first, first + count).
inline size_t first_case() { return env_count("VRGRAPH_FUZZ_FIRST", 0); }
inline size_t case_count(size_t fallback) { return env_count("VRGRAPH_FUZZ_CASES", fallback); }

// VRGRAPH_FUZZ_SHOW=1: print each case before running it.
inline bool show_cases() { return env_count("VRGRAPH_FUZZ_SHOW", 0) != 0; }

inline std::mt19937_64 case_rng(uint64_t seed, size_t index) { return std::mt19937_64(seed * 1000003u + index); }

inline size_t below(std::mt19937_64& rng, size_t n) { return n ? size_t(rng() % n) : 0; }

// Bytes that parsers treat specially: zero, sign bits, all ones, ASCII controls, a UTF-8 lead without its tail.
inline unsigned char interesting_byte(std::mt19937_64& rng) {
  static const unsigned char bytes[] = {0x00, 0x01, 0x7f, 0x80, 0xff, 0xfe, 0x1b, '\n', '\r', '\t', 0xc3, 0xed};
  return bytes[below(rng, sizeof bytes)];
}

// One to eight byte-level edits: flip a bit, set an interesting byte, insert or delete a run, duplicate a chunk,
// overwrite with random bytes, or truncate.
inline std::string mutate_bytes(std::string s, std::mt19937_64& rng) {
  const int edits = 1 + int(below(rng, 8));
  for (int e = 0; e < edits; ++e) {
    const size_t at = below(rng, s.size() + 1), len = 1 + below(rng, 16);
    switch (below(rng, 7)) {
      case 0:
        if (at < s.size()) s[at] = char(s[at] ^ (1 << below(rng, 8)));
        break;
      case 1:
        if (at < s.size()) s[at] = char(interesting_byte(rng));
        break;
      case 2: s.insert(at, std::string(len, char(interesting_byte(rng)))); break;
      case 3: s.erase(at, len); break;
      case 4:
        if (!s.empty()) {
          const size_t from = below(rng, s.size());
          s.insert(at, s.substr(from, len * 8));
        }
        break;
      case 5:
        for (size_t k = at; k < std::min(s.size(), at + len); ++k) s[k] = char(rng());
        break;
      case 6: s.resize(at); break;
    }
  }
  return s;
}

inline std::string random_bytes(std::mt19937_64& rng, size_t n) {
  std::string s(n, '\0');
  for (char& c : s) c = char(rng());
  return s;
}

// What a report must be: lines of text without a raw control byte that could drive the terminal.
inline bool printable_report(const std::string& text) {
  for (unsigned char c : text)
    if ((c < 0x20 && c != '\n') || c == 0x7f) return false;
  return true;
}

}  // namespace vrg::test::fuzz
