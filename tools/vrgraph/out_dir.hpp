// `run --out-dir`: created only once there is something to put in it (after the graph has run), and removed again
// when nothing could be written to it, so a refused or failed run leaves no new folder behind.
#pragma once

#include <string>

namespace vrg::tool {

class OutDir {
 public:
  // Creates `path` (and its parents) when `used` and it does not exist; throws RuntimeFailure when it cannot.
  OutDir(const std::string& path, bool used);
  ~OutDir();  // removes the folder it created unless keep() was called; only while it is empty
  OutDir(const OutDir&) = delete;
  OutDir& operator=(const OutDir&) = delete;
  void keep() { created_ = false; }

 private:
  std::string path_;
  bool created_ = false;
};

}  // namespace vrg::tool
