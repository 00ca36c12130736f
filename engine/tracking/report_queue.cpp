#include "tracking/report_queue.hpp"

#include <algorithm>

#include "tracking/rift_reports.hpp"

namespace vrg::tracking {

ReportQueue::ReportQueue(size_t capacity) : slots_(std::max<size_t>(1, capacity)), spare_(slots_.size()) {}

void ReportQueue::push(const RawReport& report) {
  std::lock_guard lock(mutex_);
  if (count_ == slots_.size()) {
    ++drops_.reports;
    drops_.samples += uint64_t(claimed_sample_count(slots_[head_].view()));
    head_ = (head_ + 1) % slots_.size();
    --count_;
  }
  slots_[(head_ + count_) % slots_.size()] = report;
  ++count_;
}

size_t ReportQueue::drain(std::vector<RawReport>& out) {
  size_t head = 0, count = 0;
  {
    std::lock_guard lock(mutex_);
    std::swap(slots_, spare_);
    std::swap(head, head_);
    std::swap(count, count_);
  }
  for (size_t i = 0; i < count; ++i) out.push_back(spare_[(head + i) % spare_.size()]);
  return count;
}

QueueDrops ReportQueue::drops() const {
  std::lock_guard lock(mutex_);
  return drops_;
}

}  // namespace vrg::tracking
