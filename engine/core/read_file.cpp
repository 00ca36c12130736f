#include "core/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/text.hpp"

namespace vrg {

std::optional<std::string> read_regular_file(const std::string& path, size_t max_bytes, std::string& why) {
  // O_NONBLOCK: opening a FIFO without a writer would otherwise block before fstat could refuse it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    why = std::strerror(errno);
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    why = "it is a folder, not a file";
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    why = "it is not a regular file (a FIFO, socket or device)";
    return std::nullopt;
  }
  const auto too_large = [&](uint64_t bytes) {
    why = "it is larger than the " + human_bytes(max_bytes) + " limit (" + human_bytes(bytes) + ")";
  };
  if (uint64_t(st.st_size) > max_bytes) {
    too_large(uint64_t(st.st_size));
    return std::nullopt;
  }
  // Read until end of file rather than trusting st_size, which a file growing meanwhile outdates; one byte past the
  // limit is enough to know it was exceeded.
  std::string bytes;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      why = std::strerror(errno);
      return std::nullopt;
    }
    if (n == 0) break;
    bytes.append(buf, size_t(n));
    if (bytes.size() > max_bytes) {
      too_large(bytes.size());
      return std::nullopt;
    }
  }
  return bytes;
}

}  // namespace vrg
