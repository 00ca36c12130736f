#include "io/exr_header.hpp"

#include <cstdint>
#include <fstream>

namespace vrg::io {
namespace {

constexpr uint32_t kMultiPartFlag = 0x1000;  // bit 12 of the version field
constexpr size_t kMaxNameBytes = 256;        // 255 characters with the long-names flag, and the terminator

// A null-terminated string of at most kMaxNameBytes; false when it runs past that or past the end of the file.
bool read_name(std::ifstream& in, std::string& out) {
  out.clear();
  for (char c; in.get(c);) {
    if (c == '\0') return true;
    if (out.size() + 1 >= kMaxNameBytes) return false;
    out += c;
  }
  return false;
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
  const uint64_t file_size = uint64_t(in.tellg());
  in.seekg(4);  // past the magic number
  uint32_t version = 0;
  if (!read_u32(in, version)) return ": corrupt or truncated OpenEXR file (no version field)";
  const bool multipart = version & kMultiPartFlag;
  for (;;) {  // each pass reads at least one byte, so the walk ends with the file
    std::string name, type;
    for (;;) {
      if (!read_name(in, name))
        return ": corrupt or truncated OpenEXR file (a header attribute name is unterminated or too long)";
      if (name.empty()) break;  // the end of this header
      uint32_t size = 0;
      if (!read_name(in, type) || !read_u32(in, size))
        return ": corrupt or truncated OpenEXR file (header attribute '" + name + "' is cut short)";
      const uint64_t at = uint64_t(in.tellg());
      if (int32_t(size) < 0 || at + size > file_size)
        return ": corrupt or truncated OpenEXR file (header attribute '" + name + "' claims " +
               std::to_string(int32_t(size)) + " bytes, beyond the end of the file)";
      in.seekg(std::streamoff(at + size));
    }
    if (!multipart) return {};
    // A multi-part file's headers end with an empty header: one more terminating byte.
    if (in.peek() == 0) return {};
    if (in.peek() == std::char_traits<char>::eof()) return ": corrupt or truncated OpenEXR file (headers cut short)";
  }
}

}  // namespace vrg::io
