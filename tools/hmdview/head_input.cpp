#include "head_input.hpp"

#include "core/diagnostics.hpp"
#include "optics/head_pose.hpp"
#include "tracking/clock.hpp"
#include "tracking/hidapi_device.hpp"
#include "window.hpp"

namespace vrg::hmdview {

void HeadInput::check(const HeadInputOptions& o) {
  if (o.mouse && !o.tracker.empty()) throw InputError("give --tracker or --mouse, not both");
  if (!o.mouse && o.tracker.empty()) throw InputError("give --tracker auto|replay:FILE, or --mouse to look with the mouse");
  if (o.as_fast_as_possible && o.tracker.rfind("replay:", 0) != 0)
    throw InputError("--as-fast-as-possible replays a recording on the frame clock: it needs --tracker replay:FILE");
}

HeadInput::HeadInput(const HeadInputOptions& o, const Window& window) : options_(o), window_(window) {
  check(o);
  if (o.mouse) return;
  tracking::PoseSourceOptions so;
  so.prediction_horizon_s = o.prediction_horizon_s;
  so.pace_replay = !o.as_fast_as_possible;
  source_ = tracking::open_pose_source(o.tracker, so);
  frame_clock_ = o.as_fast_as_possible;
}

HeadInput::~HeadInput() = default;

std::optional<graph::ProvidedPose> HeadInput::pose_at(double display_time_s) {
  if (options_.mouse)
    return graph::ProvidedPose{{{0, 0, 0}, optics::from_yaw_pitch_roll_deg(window_.yaw_deg(), window_.pitch_deg(), 0)},
                               tracking::steady_now_s()};
  const auto p = source_->pose_at(display_time_s);
  if (!p) return std::nullopt;
  return graph::ProvidedPose{{{0, 0, 0}, p->orientation}, p->sample_time_s};
}

bool HeadInput::ended() const { return source_ && source_->stats().ended; }

std::string HeadInput::description() const {
  if (options_.mouse) return "the mouse (drag to look)";
  return source_->info().description + (frame_clock_ ? " on the frame clock" : "");
}

}  // namespace vrg::hmdview
