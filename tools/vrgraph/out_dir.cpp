#include "out_dir.hpp"

#include <filesystem>

#include "core/diagnostics.hpp"

namespace vrg::tool {

OutDir::OutDir(const std::string& path, bool used) : path_(path) {
  if (!used || std::filesystem::exists(path)) return;
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw RuntimeFailure("cannot create output folder '" + path + "': " + ec.message());
  created_ = true;
}

OutDir::~OutDir() {
  std::error_code ec;
  if (created_) std::filesystem::remove(path_, ec);  // fails, and so keeps it, when something is in it
}

}  // namespace vrg::tool
