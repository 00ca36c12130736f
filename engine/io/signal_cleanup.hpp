// Temporary files that a SIGINT (Ctrl-C), SIGTERM (kill) or SIGHUP (a closed terminal) must not leave behind. While a
// RemoveOnSignal exists, one of those signals removes its file and then ends the process as the signal would have
// (the exit status still says which signal). The handlers are installed on first use, and only for signals whose
// disposition is still the default: a program that ignores SIGHUP (nohup) or handles a signal itself keeps doing so.
#pragma once

#include <string>

namespace vrg::io {

class RemoveOnSignal {
 public:
  explicit RemoveOnSignal(const std::string& path);
  ~RemoveOnSignal();
  RemoveOnSignal(const RemoveOnSignal&) = delete;
  RemoveOnSignal& operator=(const RemoveOnSignal&) = delete;

 private:
  int slot_;
};

// While one exists, those signals wait: a signal that arrives meanwhile, on any thread, takes effect when the last
// one is destroyed. For the renames of an output batch, which must all happen or be undone, never half.
class DeferSignals {
 public:
  DeferSignals();
  ~DeferSignals();
  DeferSignals(const DeferSignals&) = delete;
  DeferSignals& operator=(const DeferSignals&) = delete;
};

}  // namespace vrg::io
