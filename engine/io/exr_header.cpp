#include "io/exr_header.hpp"

#include <cstdint>
#include <fstream>

namespace vrg::io {
namespace {

constexpr uint32_t kMultiPartFlag = 0x1000;  // bit 12 of the version field
constexpr size_t kMaxNameBytes = 256;        // 255 characters with the long-names flag, and the terminator

enum class Name { read, too_long, cut_short };

// A null-terminated string of at most kMaxNameBytes.
Name read_name(std::ifstream& in, std::string& out) {
  out.clear();
  for (char c; in.get(c);) {
    if (c == '\0') return Name::read;
    if (out.size() + 1 >= kMaxNameBytes) return Name::too_long;
    out += c;
  }
  return Name::cut_short;
}

bool read_u32(std::ifstream& in, uint32_t& v) {
  unsigned char b[4];
  if (!in.read(reinterpret_cast<char*>(b), 4)) return false;
  v = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;  // little-endian
  return true;
}

}  // namespace

std::string exr_header_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};  // the checks before this one report it
  const std::string cut_short = ": corrupt or truncated OpenEXR file (a header is cut short)";
  const uint64_t file_size = uint64_t(in.tellg());
  in.seekg(4);  // past the magic number
  uint32_t version = 0;
  if (!read_u32(in, version)) return cut_short;
  const bool multipart = version & kMultiPartFlag;
  for (;;) {  // each pass reads at least one byte, so the walk ends with the file
    std::string name, type;
    for (;;) {
      const Name n = read_name(in, name);
      if (n == Name::too_long)
        return ": corrupt or truncated OpenEXR file (a header attribute's name is longer than 255 characters)";
      if (n == Name::cut_short) return cut_short;
      if (name.empty()) break;  // the end of this header
      uint32_t size = 0;
      if (read_name(in, type) != Name::read || !read_u32(in, size)) return cut_short;
      const uint64_t at = uint64_t(in.tellg());
      if (int32_t(size) < 0 || at + size > file_size)
        return ": corrupt or truncated OpenEXR file (header attribute '" + name + "' claims " +
               std::to_string(int32_t(size)) + " bytes, beyond the end of the file)";
      in.seekg(std::streamoff(at + size));
    }
    if (!multipart) return {};
    // A multi-part file's headers end with an empty header: one more terminating byte.
    if (in.peek() == 0) return {};
    if (in.peek() == std::char_traits<char>::eof()) return cut_short;
  }
}

}  // namespace vrg::io
