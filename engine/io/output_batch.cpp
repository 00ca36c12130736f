#include "io/output_batch.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/diagnostics.hpp"

namespace vrg::io {
namespace {

struct OldFile {
  bool existed = false;
  std::string kept;  // a hard link to it, or "" when the file system has none (then it cannot be put back)
};

// The file at the target, kept under a fresh hidden name so it can be put back.
OldFile keep_old_file(const TempFile& file) {
  struct stat st {};
  if (::lstat(file.target().c_str(), &st) != 0) return {};
  if (!S_ISREG(st.st_mode)) return {true, {}};
  const std::string name = std::filesystem::path(file.target()).filename().string();
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string backup = hidden_sibling_template(file.folder(), name, "old");
    const int fd = ::mkstemp(backup.data());  // a fresh name; the link below takes its place
    if (fd < 0) return {true, {}};
    ::close(fd);
    ::unlink(backup.c_str());
    if (::link(file.target().c_str(), backup.c_str()) == 0) return {true, backup};
    if (errno != EEXIST) break;
  }
  return {true, {}};
}

}  // namespace

std::string resolved_output_path(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  return ec ? path : p.string();
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  Diagnostics diag;
  std::vector<std::pair<std::string, std::string>> seen;  // resolved path, option
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    const std::string resolved = resolved_output_path(path);
    for (const auto& [other_path, other_option] : seen)
      if (other_path == resolved)
        diag.error({option + " " + path, 0, 0}, "'" + path + "' is also written by " + other_option + "; give each output its own file");
    seen.emplace_back(resolved, option + " " + path);
  }
  if (diag.has_errors()) throw InputError(diag);
}

void OutputBatch::add(const std::string& path, std::string_view bytes) {
  if (std::find(paths_.begin(), paths_.end(), path) != paths_.end())
    throw std::logic_error("OutputBatch: '" + path + "' is added twice");
  TempFile file(path);
  file.write(bytes);
  file.sync();
  files_.push_back(std::move(file));
  paths_.push_back(path);
}

void OutputBatch::commit() {
  const DeferSignals hold;
  std::vector<OldFile> replaced;  // per file already renamed over its target
  for (TempFile& f : files_) {
    OldFile old = keep_old_file(f);
    try {
      f.rename_over_target();
    } catch (const RuntimeFailure& e) {
      if (!old.kept.empty()) ::unlink(old.kept.c_str());
      for (size_t i = replaced.size(); i-- > 0;) {
        const std::string& target = paths_[i];
        if (!replaced[i].kept.empty()) ::rename(replaced[i].kept.c_str(), target.c_str());
        else if (!replaced[i].existed) ::unlink(target.c_str());
      }
      files_.clear();  // the temporaries not yet renamed
      throw RuntimeFailure(std::string(e.what()) + (replaced.empty() ? "; no output was written"
                                                                      : "; the outputs written before it were undone"));
    }
    replaced.push_back(std::move(old));
  }
  for (const OldFile& o : replaced)
    if (!o.kept.empty()) ::unlink(o.kept.c_str());
  std::vector<std::string> folders;
  for (const TempFile& f : files_)
    if (std::find(folders.begin(), folders.end(), f.folder()) == folders.end()) folders.push_back(f.folder());
  for (const std::string& d : folders) sync_folder(d);
  files_.clear();
}

}  // namespace vrg::io
