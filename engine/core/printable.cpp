#include "core/printable.hpp"

namespace vrg {
namespace {

// The length of the valid UTF-8 sequence starting at s[i] (1 to 4), or 0 when the bytes there are not one.
// Overlong forms, surrogates and code points above U+10FFFF are invalid (RFC 3629, section 4).
size_t utf8_length(std::string_view s, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  size_t n = 0;
  unsigned lo = 0x80, hi = 0xbf;  // the allowed range of the second byte
  if (b0 >= 0xc2 && b0 <= 0xdf) n = 2;
  else if (b0 == 0xe0) n = 3, lo = 0xa0;
  else if (b0 >= 0xe1 && b0 <= 0xec) n = 3;
  else if (b0 == 0xed) n = 3, hi = 0x9f;
  else if (b0 >= 0xee && b0 <= 0xef) n = 3;
  else if (b0 == 0xf0) n = 4, lo = 0x90;
  else if (b0 >= 0xf1 && b0 <= 0xf3) n = 4;
  else if (b0 == 0xf4) n = 4, hi = 0x8f;
  else return 0;
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  return n;
}

void append_hex(std::string& out, unsigned char ch) {
  static const char* hex = "0123456789abcdef";
  out += "\\x";
  out += hex[ch >> 4];
  out += hex[ch & 15];
}

enum class Keep { nothing, newlines, controls };

std::string escape(std::string_view s, Keep keep) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const size_t n = utf8_length(s, i);
    const auto b0 = static_cast<unsigned char>(s[i]);
    if (n == 0) {
      append_hex(out, b0);
      ++i;
      continue;
    }
    // C1 controls U+0080..U+009F are C2 80..C2 9F; U+009B is a one-byte CSI on some terminals.
    const bool control = (n == 1 && (b0 < 0x20 || b0 == 0x7f)) ||
                         (n == 2 && b0 == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0);
    const bool kept = keep == Keep::controls || (keep == Keep::newlines && b0 == '\n');
    if (control && !kept) {
      for (size_t k = 0; k < n; ++k) append_hex(out, static_cast<unsigned char>(s[i + k]));
    } else {
      out.append(s.substr(i, n));
    }
    i += n;
  }
  return out;
}

}  // namespace

std::string printable(std::string_view text) { return escape(text, Keep::nothing); }
std::string printable_text(std::string_view text) { return escape(text, Keep::newlines); }
std::string valid_utf8(std::string_view text) { return escape(text, Keep::controls); }

}  // namespace vrg
