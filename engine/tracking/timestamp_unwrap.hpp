// Unwrapping the Rift's wrapping timestamps (docs/tracking.md, timestamps): the u16 ms stamps of the DK1 wrap every
// 65.5 s, the u32 µs stamps of the DK2/CV1 every 71.6 min. Each stamp is placed by its signed difference from the
// previous accepted one, so any wrap-around between two reports less than half a period apart is undone.
#pragma once

#include <cstdint>
#include <optional>

namespace vrg::tracking {

class TimestampUnwrapper {
 public:
  explicit TimestampUnwrapper(int bits);

  // The signed difference of raw from the last accepted stamp, in ticks, in [-2^(bits-1), 2^(bits-1)).
  // nullopt before the first accepted stamp.
  std::optional<int64_t> difference(uint32_t raw) const;
  // Makes raw the last accepted stamp and returns its unwrapped tick count (the first stamp unwraps to itself).
  int64_t accept(uint32_t raw);
  // Forgets the history: the next stamp starts a new count at its own value.
  void reset() { last_.reset(); }

 private:
  int bits_;
  uint64_t mask_;
  std::optional<uint32_t> last_;
  int64_t ticks_ = 0;
};

}  // namespace vrg::tracking
