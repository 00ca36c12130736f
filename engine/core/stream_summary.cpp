#include "core/stream_summary.hpp"

#include <algorithm>
#include <cmath>

namespace vrg {
namespace {

// Bins from kLow to kHigh (values outside go to the end bins; the end values are clamped to the exact min and max),
// each 1 + kStep times the one below: about 276,000 bins, 1.1 MB.
constexpr double kLow = 1e-6, kHigh = 1e6, kStep = 1e-4;
const double kLogStep = std::log1p(kStep);
const size_t kBins = size_t(std::ceil(std::log(kHigh / kLow) / kLogStep)) + 1;

size_t bin_of(double v) {
  if (!(v > kLow)) return 0;
  if (!(v < kHigh)) return kBins - 1;  // +inf too, whose logarithm no size_t holds
  return std::min(kBins - 1, size_t(std::log(v / kLow) / kLogStep));
}

// The middle of bin i, in relative terms.
double bin_value(size_t i) { return kLow * std::exp((double(i) + 0.5) * kLogStep); }

}  // namespace

void StreamSummary::to_bins(double value) { ++bins_[bin_of(value)]; }

void StreamSummary::add(double value) {
  if (std::isnan(value)) return;
  min_ = count_ ? std::min(min_, value) : value;
  max_ = count_ ? std::max(max_, value) : value;
  sum_ += value;
  ++count_;
  if (bins_.empty()) {
    exact_.push_back(value);
    if (exact_.size() <= kExact) return;
    bins_.assign(kBins, 0);
    for (double v : exact_) to_bins(v);
    exact_.clear();
    exact_.shrink_to_fit();
    return;
  }
  to_bins(value);
}

Summary StreamSummary::summary() const {
  if (bins_.empty()) return summarize(exact_);
  Summary s;
  s.count = int(count_);
  s.min = min_;
  s.max = max_;
  s.mean = sum_ / double(count_);
  // Nearest rank, as summarize() takes p95 and p99; the median too (there is no middle pair to average in a bin).
  auto rank = [&](double q) {
    const uint64_t k = std::max<uint64_t>(uint64_t(std::ceil(q * double(count_))), 1);
    uint64_t seen = 0;
    for (size_t i = 0; i < bins_.size(); ++i) {
      seen += bins_[i];
      // The end bins also hold what lies beyond them: the exact min and max stand for those.
      if (seen >= k) return i == 0 ? min_ : i + 1 == bins_.size() ? max_ : std::clamp(bin_value(i), min_, max_);
    }
    return max_;
  };
  s.median = rank(0.5);
  s.p95 = rank(0.95);
  s.p99 = rank(0.99);
  return s;
}

}  // namespace vrg
