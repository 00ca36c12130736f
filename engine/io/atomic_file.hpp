// Atomic file replacement (docs/design.md, command-line contract): a failed run never leaves a partial output file and
// never replaces a good file with a bad one.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "io/temp_file.hpp"  // write_bytes_to

namespace vrg::io {

// Calls write_to with the path of a fresh temporary file in the target's folder (io/temp_file.hpp: removed on failure
// and on SIGINT, SIGTERM and SIGHUP), fsyncs it, then renames it over path. write_to may open the temporary path by
// name and truncate it.
//
// On any failure the temporary file is removed and the target is untouched. OS failures throw vrg::RuntimeFailure
// naming path and the OS reason ("cannot write 'out/a.exr': No space left on device"); a missing folder gives
// "cannot write 'PATH': folder 'DIR' does not exist". An exception thrown by write_to propagates unchanged.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& temp_path)>& write_to);

// write_file_atomically with bytes already encoded in memory. Writing them here, rather than letting a library
// write the file, means every short write or full disk is reported with its errno.
void write_bytes_atomically(const std::string& path, std::string_view bytes);

}  // namespace vrg::io
