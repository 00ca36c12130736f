#include "io/atomic_file.hpp"

#include "io/temp_file.hpp"

namespace vrg::io {

void write_file_atomically(const std::string& path,
                           const std::function<void(const std::string& temp_path)>& write_to) {
  TempFile temp(path);
  write_to(temp.path());  // an exception leaves through here; TempFile removes the file
  // fsync before rename: otherwise a crash soon after could leave the new name pointing at an empty file, which is
  // exactly the "good file replaced by a bad one" the contract forbids.
  temp.sync();
  temp.rename_over_target();
  sync_folder(temp.folder());
}

void write_bytes_atomically(const std::string& path, std::string_view bytes) {
  write_file_atomically(path, [&](const std::string& temp_path) { write_bytes_to(temp_path, bytes, path); });
}

}  // namespace vrg::io
