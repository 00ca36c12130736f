// The bounded queue between a device's reader thread and the consumer (docs/tracking.md, streaming). A push never
// waits for the consumer: when the queue is full the oldest report is dropped and counted, with the samples it
// carried, so a slow consumer loses old samples and the reader keeps reading.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <vector>

namespace vrg::tracking {

inline constexpr size_t kMaxReportBytes = 256;

struct RawReport {
  double host_time_s = 0;  // when the read returned
  uint16_t size = 0;
  std::array<uint8_t, kMaxReportBytes> bytes{};
  std::span<const uint8_t> view() const { return std::span(bytes).first(size); }
};

struct QueueDrops {
  uint64_t reports = 0;
  uint64_t samples = 0;
};

class ReportQueue {
 public:
  explicit ReportQueue(size_t capacity);

  // The reader holds the lock only to copy one report in.
  void push(const RawReport& report);
  // Appends every queued report to out, oldest first; returns how many. One consumer thread: it holds the lock
  // only to swap the ring with a spare one, and copies out after.
  size_t drain(std::vector<RawReport>& out);
  QueueDrops drops() const;
  size_t capacity() const { return slots_.size(); }

 private:
  mutable std::mutex mutex_;
  std::vector<RawReport> slots_;  // a ring: count_ reports from head_
  std::vector<RawReport> spare_;  // the consumer's, between drains
  size_t head_ = 0, count_ = 0;
  QueueDrops drops_;
};

}  // namespace vrg::tracking
