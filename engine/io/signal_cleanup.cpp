#include "io/signal_cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace vrg::io {
namespace {

// The registry is read by the signal handler, so it is lock-free for readers: fixed chunks of atomic slots, each
// null or a path owned by the registry. Chunks are allocated on demand and never freed.
constexpr size_t kChunkSlots = 256;
constexpr size_t kChunks = 256;  // 65536 files at once
using Slot = std::atomic<char*>;
std::atomic<Slot*> g_chunks[kChunks];
std::mutex g_mutex;             // registration and removal, never taken by the handler
std::vector<char*> g_retired;   // paths a running handler may still read: kept, never freed
std::atomic<int> g_in_handler{0};
std::atomic<int> g_deferring{0};
std::atomic<int> g_pending{0};  // a signal that arrived while deferred
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
std::once_flag g_installed;

void remove_registered() {
  for (std::atomic<Slot*>& c : g_chunks) {
    Slot* chunk = c.load();
    if (!chunk) continue;
    for (size_t i = 0; i < kChunkSlots; ++i)
      if (char* p = chunk[i].load()) ::unlink(p);  // async-signal-safe
  }
}

// Ends the process the way `sig` would have: default action, delivered once this handler returns.
void end_with(int sig) {
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
}

void on_signal(int sig) {
  const int saved_errno = errno;
  g_in_handler.fetch_add(1);
  if (g_deferring.load() > 0) {
    g_pending.store(sig);
  } else {
    remove_registered();
    end_with(sig);
  }
  g_in_handler.fetch_sub(1);
  errno = saved_errno;
}

void install() {
  for (int sig : kSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;  // ignored or handled by the program
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int s : kSignals) sigaddset(&sa.sa_mask, s);  // one handler at a time
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace

RemoveOnSignal::RemoveOnSignal(const std::string& path) {
  std::call_once(g_installed, install);
  char* copy = new char[path.size() + 1];
  std::memcpy(copy, path.c_str(), path.size() + 1);
  std::lock_guard lock(g_mutex);
  for (size_t c = 0; c < kChunks; ++c) {
    Slot* chunk = g_chunks[c].load();
    if (!chunk) {
      chunk = new Slot[kChunkSlots]();
      g_chunks[c].store(chunk);
    }
    for (size_t i = 0; i < kChunkSlots; ++i) {
      char* expected = nullptr;
      if (chunk[i].compare_exchange_strong(expected, copy)) {
        slot_ = int(c * kChunkSlots + i);
        return;
      }
    }
  }
  delete[] copy;
  throw std::length_error("more than 65536 temporary files at once");
}

RemoveOnSignal::~RemoveOnSignal() {
  std::lock_guard lock(g_mutex);
  char* p = g_chunks[size_t(slot_) / kChunkSlots].load()[size_t(slot_) % kChunkSlots].exchange(nullptr);
  // A handler that started before the exchange may be reading p; one that starts after cannot see it.
  if (g_in_handler.load() > 0) g_retired.push_back(p);
  else delete[] p;
}

DeferSignals::DeferSignals() {
  std::call_once(g_installed, install);
  g_deferring.fetch_add(1);
}

DeferSignals::~DeferSignals() {
  if (g_deferring.fetch_sub(1) != 1) return;
  if (const int sig = g_pending.exchange(0)) {
    remove_registered();
    end_with(sig);
  }
}

}  // namespace vrg::io
