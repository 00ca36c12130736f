#include "tracking/timestamp_unwrap.hpp"

namespace vrg::tracking {

TimestampUnwrapper::TimestampUnwrapper(int bits) : bits_(bits), mask_((uint64_t(1) << bits) - 1) {}

std::optional<int64_t> TimestampUnwrapper::difference(uint32_t raw) const {
  if (!last_) return std::nullopt;
  const uint64_t forward = (uint64_t(raw) - uint64_t(*last_)) & mask_;  // modulo 2^bits
  const uint64_t half = uint64_t(1) << (bits_ - 1);
  return forward >= half ? int64_t(forward) - int64_t(mask_ + 1) : int64_t(forward);
}

int64_t TimestampUnwrapper::accept(uint32_t raw) {
  raw = uint32_t(raw & mask_);
  if (const std::optional<int64_t> d = difference(raw)) {
    ticks_ += *d;
  } else {
    ticks_ = raw;
  }
  last_ = raw;
  return ticks_;
}

}  // namespace vrg::tracking
