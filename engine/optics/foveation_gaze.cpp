// Foveation plans that follow a moving gaze (foveation.hpp: move_gaze, max_render_px).
#include <algorithm>
#include <cmath>

#include "optics/foveation.hpp"

namespace vrg::optics {

FoveationPlan move_gaze(const FoveationPlan& rest, const FoveationGeometry& g) {
  detail::validate_geometry(g, AcuityModel{});
  FoveationPlan plan = rest;
  plan.rendered_pixels = 0;
  for (size_t i = 0; i < plan.layers.size(); ++i) {
    LayerPlan& l = plan.layers[i];
    detail::PixelSquare sq{0, 0, int(g.display_px.width), int(g.display_px.height)};
    if (i + 1 < plan.layers.size()) sq = detail::layer_square(g, l.eccentricity_deg);
    l.x0 = sq.x0, l.y0 = sq.y0, l.x1 = sq.x1, l.y1 = sq.y1;
    l.render_px = sq.empty() ? Extent{0, 0}
                             : Extent{detail::render_size(sq.x1 - sq.x0, l.sampling_factor),
                                      detail::render_size(sq.y1 - sq.y0, l.sampling_factor)};
    plan.rendered_pixels += l.render_px.pixels();
  }
  plan.savings = double(plan.display_pixels) / double(plan.rendered_pixels);
  return plan;
}

Extent max_render_px(const FoveationGeometry& g, const LayerPlan& l) {
  const double r = std::isinf(l.eccentricity_deg) ? INFINITY : square_half_size_px(g, l.eccentricity_deg);
  auto span = [&](uint32_t display) {
    const double widest = std::ceil(2 * r) + 1;
    return int(std::min(double(display), widest));
  };
  return {detail::render_size(span(g.display_px.width), l.sampling_factor),
          detail::render_size(span(g.display_px.height), l.sampling_factor)};
}

}  // namespace vrg::optics
