#include "io/temp_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/diagnostics.hpp"

namespace vrg::io {
namespace {

std::string os_reason(int err) { return std::strerror(err); }

// The process umask, without the set-and-restore dance of umask(2), which races with other threads creating files.
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  return 022;  // the usual default, for kernels without the field
}

mode_t final_mode(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;
  return 0666 & ~current_umask();
}

std::string folder_of(const std::string& path) {
  const std::filesystem::path target(path);
  return target.has_parent_path() ? target.parent_path().string() : std::string(".");
}

}  // namespace

void fail_to_write(const std::string& path, const std::string& why) {
  throw RuntimeFailure("cannot write '" + path + "': " + why);
}

TempFile::TempFile(const std::string& target) : target_(target) {
  if (target.empty()) fail_to_write(target, "empty file name");
  const std::string name = std::filesystem::path(target).filename().string();
  if (name.empty() || name == "." || name == "..") fail_to_write(target, "not a file name");
  const std::string dir = folder();
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) fail_to_write(target, "folder '" + dir + "' does not exist");
    fail_to_write(target, "folder '" + dir + "': " + os_reason(errno));
  }
  if (!S_ISDIR(st.st_mode)) fail_to_write(target, "'" + dir + "' is not a folder");
  // Checked up front so the caller does not encode a whole image only to have the rename refuse.
  if (::stat(target.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail_to_write(target, "it is a folder");

  const std::string templ = hidden_sibling_template(dir, name, "tmp");
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  int fd = -1, err = 0;
  {
    const DeferSignals hold;  // no signal may fall between the file's creation and its registration
    fd = ::mkstemp(buf.data());
    err = errno;
    if (fd >= 0) {
      path_ = buf.data();
      try {
        on_signal_ = std::make_unique<RemoveOnSignal>(path_);
      } catch (...) {
        ::close(fd);
        ::unlink(path_.c_str());  // a constructor that throws gets no destructor
        throw;
      }
    }
  }
  if (fd < 0) fail_to_write(target, "cannot create a temporary file in '" + dir + "': " + os_reason(err));
  if (::fchmod(fd, final_mode(target)) != 0) {
    err = errno;
    ::close(fd);
    ::unlink(path_.c_str());
    fail_to_write(target, os_reason(err));
  }
  // Callers and libraries open the file by name, so it is not held open meanwhile.
  ::close(fd);
}

TempFile::~TempFile() {
  if (!path_.empty()) ::unlink(path_.c_str());
}

TempFile::TempFile(TempFile&& other) noexcept
    : target_(std::move(other.target_)), path_(std::move(other.path_)), on_signal_(std::move(other.on_signal_)) {
  other.path_.clear();
}

std::string TempFile::folder() const { return folder_of(target_); }

namespace {

// Writes bytes to the existing file temp_path opened with `flags` (truncating or appending).
void write_opened(const std::string& temp_path, int flags, std::string_view bytes, const std::string& target_path) {
  const int fd = ::open(temp_path.c_str(), O_WRONLY | O_CLOEXEC | flags);
  if (fd < 0) fail_to_write(target_path, os_reason(errno));
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // write() returning 0 for a regular file means no progress is possible; report it rather than spin.
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail_to_write(target_path, os_reason(err));
    }
    p += n;
    left -= size_t(n);
  }
  // close() can be where a network file system reports a failed write.
  if (::close(fd) != 0) fail_to_write(target_path, os_reason(errno));
}

}  // namespace

void write_bytes_to(const std::string& temp_path, std::string_view bytes, const std::string& target_path) {
  write_opened(temp_path, O_TRUNC, bytes, target_path);
}

void TempFile::write(std::string_view bytes) const { write_bytes_to(path_, bytes, target_); }

void TempFile::append(std::string_view bytes) const { write_opened(path_, O_APPEND, bytes, target_); }

void TempFile::sync() const {
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_to_write(target_, os_reason(errno));
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail_to_write(target_, os_reason(err));
  }
  if (::close(fd) != 0) fail_to_write(target_, os_reason(errno));
}

void TempFile::rename_over_target() {
  if (::rename(path_.c_str(), target_.c_str()) != 0) fail_to_write(target_, os_reason(errno));
  path_.clear();
  on_signal_.reset();
}

void sync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

std::string hidden_sibling_template(const std::string& folder, const std::string& name, const std::string& kind) {
  return folder + "/." + name.substr(0, 200) + "." + kind + "-XXXXXX";
}

}  // namespace vrg::io
