// The temporary file behind every output (io/atomic_file.hpp, io/output_batch.hpp): ".NAME.tmp-XXXXXX" in the
// target's own folder, so the final rename stays on one file system and is atomic, and hidden, so one left by a power
// cut does not pass for an output. It is removed when the TempFile is destroyed without having been renamed, and by
// SIGINT, SIGTERM and SIGHUP while it exists (io/signal_cleanup.hpp).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "io/signal_cleanup.hpp"

namespace vrg::io {

class TempFile {
 public:
  // Creates the file, with the mode a plain open() would give the target (the old file's mode when replacing one,
  // else 0666 less the umask). Failures throw vrg::RuntimeFailure naming `target`: "cannot write 'out/a.exr': folder
  // 'out' does not exist", "... it is a folder", "... cannot create a temporary file in 'out': Permission denied".
  explicit TempFile(const std::string& target);
  ~TempFile();
  TempFile(TempFile&&) noexcept;
  TempFile& operator=(TempFile&&) = delete;

  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }
  std::string folder() const;

  // Replaces the file's content with `bytes` (every short write or full disk reported with its errno).
  void write(std::string_view bytes) const;
  // Adds `bytes` at its end, the same way: an output written as it is made (hmdview's --stats).
  void append(std::string_view bytes) const;
  // fsync, so the rename can never leave the target's name on a file whose data did not reach the disk.
  void sync() const;
  // Renames the file over the target; afterwards this no longer owns it. Throws RuntimeFailure naming the target.
  void rename_over_target();

 private:
  std::string target_, path_;
  std::unique_ptr<RemoveOnSignal> on_signal_;
};

// Writes bytes to the (existing) file temp_path, truncating it. Failures throw vrg::RuntimeFailure naming
// target_path, the file the user asked for, rather than the temporary name.
void write_bytes_to(const std::string& temp_path, std::string_view bytes, const std::string& target_path);

// Makes renames in `folder` durable. Best effort: some file systems refuse fsync on a folder, and by then the new
// files are complete and in place.
void sync_folder(const std::string& folder);

// A mkstemp() template for a hidden file beside `name` in `folder`, "FOLDER/.NAME.KIND-XXXXXX", its name kept within
// NAME_MAX (255) however long `name` is: temporaries ("tmp") and kept old files ("old").
std::string hidden_sibling_template(const std::string& folder, const std::string& name, const std::string& kind);

// "cannot write 'PATH': WHY" as a vrg::RuntimeFailure.
[[noreturn]] void fail_to_write(const std::string& path, const std::string& why);

}  // namespace vrg::io
