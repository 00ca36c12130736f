// The output files of one run, committed together or not at all (the command-line contract: a failed run never
// replaces a good file with a bad one, and that holds for the run as a whole, not only for each file).
//
// add() writes each file in full to its own temporary beside its target (io/temp_file.hpp) and syncs it; nothing is
// visible yet. commit() then renames every temporary over its target, with SIGINT, SIGTERM and SIGHUP held until it
// is done. When a rename fails, the targets already replaced get their old files back (kept as hidden hard links
// ".NAME.old-XXXXXX" until the commit succeeds) and the new ones are removed, so no target changes. A batch destroyed
// without commit() removes its temporaries.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/temp_file.hpp"

namespace vrg::io {

// The file `path` names as the OS resolves it (absolute, symbolic links resolved as far as they exist): two outputs
// with one resolved path would write one file twice, the last silently winning.
std::string resolved_output_path(const std::string& path);

// Throws vrg::InputError when two of `outputs` (OPTION -> PATH, for example "--csv" -> "a.csv") name one file,
// naming both options. Empty paths are skipped.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

class OutputBatch {
 public:
  // Failures throw vrg::RuntimeFailure naming `path`. Adding a path twice is a std::logic_error: callers check
  // their outputs for duplicates, with messages that say where each came from.
  void add(const std::string& path, std::string_view bytes);
  // Throws RuntimeFailure naming the file that could not be put in place; then no target has changed.
  void commit();
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::vector<TempFile> files_;
  std::vector<std::string> paths_;
};

}  // namespace vrg::io
