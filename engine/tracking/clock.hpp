// Host time for the tracker, in seconds as double (docs/tracking.md, time). A live device runs on SteadyClock
// (std::chrono::steady_clock); tests and recorded devices can run on a ManualClock, whose time only moves when a
// reader waits on it, so streaming tests are exact and take no real time.
#pragma once

#include <atomic>

namespace vrg::tracking {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;
  // Returns once now_s() >= t_s (at once when it already is).
  virtual void sleep_until_s(double t_s) = 0;
};

// std::chrono::steady_clock seconds.
double steady_now_s();

class SteadyClock : public Clock {
 public:
  double now_s() const override { return steady_now_s(); }
  void sleep_until_s(double t_s) override;
};

// The process-wide steady clock live devices use.
SteadyClock& steady_clock();

// Time that jumps to whatever a sleeper waits for. Safe to read from any thread while one thread sleeps on it.
class ManualClock : public Clock {
 public:
  explicit ManualClock(double start_s = 0) : now_(start_s) {}
  double now_s() const override { return now_.load(); }
  void sleep_until_s(double t_s) override;

 private:
  std::atomic<double> now_;
};

}  // namespace vrg::tracking
