#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/diagnostics.hpp"

namespace vrg::io {

namespace {

std::string os_reason(int err) { return std::strerror(err); }

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw RuntimeFailure("cannot write '" + path + "': " + why);
}

// The process umask, without the set-and-restore dance of umask(2), which races with other threads creating files.
mode_t current_umask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) return mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  return 022;  // the usual default, for kernels without the field
}

// mkstemp creates the file with mode 0600; give the result the mode the user would get from a plain open(): the
// old file's mode when replacing one, otherwise 0666 less the umask.
mode_t final_mode(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return st.st_mode & 07777;
  return 0666 & ~current_umask();
}

// Removes the temporary file on every exit path that did not rename it.
class TempFile {
 public:
  explicit TempFile(std::string path) : path_(std::move(path)) {}
  ~TempFile() {
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }
  void release() { path_.clear(); }

 private:
  std::string path_;
};

// Makes the rename itself durable. Best effort: some file systems refuse fsync on a folder, and by now the new file
// is complete and in place, so failing the run here would report an error for an output that is fine.
void sync_folder(const std::string& dir) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temp_path)>& write_to) {
  namespace fs = std::filesystem;
  if (path.empty()) fail(path, "empty file name");
  const fs::path target(path);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") fail(path, "not a file name");
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : std::string(".");

  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) fail(path, "folder '" + dir + "' does not exist");
    fail(path, "folder '" + dir + "': " + os_reason(errno));
  }
  if (!S_ISDIR(st.st_mode)) fail(path, "'" + dir + "' is not a folder");
  // Checked up front so the caller does not encode a whole image only to have the rename refuse.
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail(path, "it is a folder");

  // Keep the temporary name within NAME_MAX (255) even for a long target name.
  std::string templ = dir + "/." + name.substr(0, 200) + ".tmp-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  int fd = ::mkstemp(buf.data());
  if (fd < 0) fail(path, "cannot create a temporary file in '" + dir + "': " + os_reason(errno));
  TempFile temp(buf.data());
  if (::fchmod(fd, final_mode(path)) != 0) {
    int err = errno;
    ::close(fd);
    fail(path, os_reason(err));
  }
  // write_to opens the file by name (OpenEXR and most libraries want a path), so do not hold it open meanwhile.
  ::close(fd);

  write_to(temp.path());  // an exception leaves through here; TempFile removes the file

  // fsync before rename: otherwise a crash soon after could leave the new name pointing at an empty file, which is
  // exactly the "good file replaced by a bad one" the contract forbids.
  fd = ::open(temp.path().c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, os_reason(errno));
  if (::fsync(fd) != 0) {
    int err = errno;
    ::close(fd);
    fail(path, os_reason(err));
  }
  if (::close(fd) != 0) fail(path, os_reason(errno));

  if (::rename(temp.path().c_str(), path.c_str()) != 0) fail(path, os_reason(errno));
  temp.release();
  sync_folder(dir);
}

void write_bytes_to(const std::string& temp_path, std::string_view bytes, const std::string& target_path) {
  int fd = ::open(temp_path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) fail(target_path, os_reason(errno));
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // write() returning 0 for a regular file means no progress is possible; report it rather than spin.
      int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(target_path, os_reason(err));
    }
    p += n;
    left -= size_t(n);
  }
  // close() can be where a network file system reports a failed write.
  if (::close(fd) != 0) fail(target_path, os_reason(errno));
}

void write_bytes_atomically(const std::string& path, std::string_view bytes) {
  write_file_atomically(path, [&](const std::string& temp_path) { write_bytes_to(temp_path, bytes, path); });
}

}  // namespace vrg::io
