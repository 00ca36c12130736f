#include "core/program_path.hpp"

#include <system_error>

namespace vrg {

std::filesystem::path program_folder() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path();
}

bool path_is_within(const std::filesystem::path& path, const std::filesystem::path& folder) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec).lexically_normal();
  const std::filesystem::path f = std::filesystem::absolute(folder, ec).lexically_normal();
  if (ec) return false;
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // the empty last element of a folder written with a trailing slash
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace vrg
