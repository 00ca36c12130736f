#include "tracker_input.hpp"

#include "tracking/clock.hpp"
#include "tracking/hidapi_device.hpp"

namespace vrg::tool {

TrackerInput open_tracker_input(const std::string& spec) {
  TrackerInput t;
  if (spec.empty()) return t;
  t.source = tracking::open_pose_source(spec);
  tracking::PoseSource* src = t.source.get();
  const bool live = src->info().live;
  t.provider = [src, live](double display_time_s) -> std::optional<graph::ProvidedPose> {
    const auto p = src->pose_at(live ? tracking::steady_now_s() : display_time_s);
    if (!p) return std::nullopt;
    return graph::ProvidedPose{{{0, 0, 0}, p->orientation}, p->sample_time_s};
  };
  return t;
}

}  // namespace vrg::tool
