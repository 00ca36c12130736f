#include "tracking/clock.hpp"

#include <chrono>
#include <thread>

namespace vrg::tracking {

double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SteadyClock::sleep_until_s(double t_s) {
  const double wait_s = t_s - now_s();
  if (wait_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
}

SteadyClock& steady_clock() {
  static SteadyClock clock;
  return clock;
}

void ManualClock::sleep_until_s(double t_s) {
  double now = now_.load();
  while (now < t_s && !now_.compare_exchange_weak(now, t_s)) {
  }
}

}  // namespace vrg::tracking
