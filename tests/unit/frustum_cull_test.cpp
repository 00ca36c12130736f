// Objects outside an eye's frustum are not drawn: the bounding-sphere test of passes/raster/camera.hpp against
// hand-placed spheres.
#include <catch2/catch.hpp>

#include <algorithm>

#include "graph/context.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/profile.hpp"
#include "passes/raster/camera.hpp"
#include "scene/scene.hpp"

using namespace vrg;

TEST_CASE("a sphere is drawn when it can touch the eye's frustum and skipped otherwise") {
  Diagnostics d;
  auto profile = optics::load_profile("desktop_1080p_600mm", graph::default_config_dirs(), d);
  REQUIRE(profile);
  scene::Scene s = scene::make_preset("ee267");  // eye at z = 800 looking at the origin, near 100, far 100000
  const passes::EyeCamera cam = passes::eye_camera(s, *profile, optics::Eye::mono, optics::DepthMode::reversed);
  // Half-width of the view at distance z from the eye: W/2 · z / d (screen W mm wide at d mm).
  const double half_w_at_800 = profile->width_mm / 2 * 800.0 / profile->viewer_distance_mm;
  CHECK(passes::sphere_in_frustum(cam, {0, 0, 0}, 1));
  CHECK(passes::sphere_in_frustum(cam, {half_w_at_800 + 5, 0, 0}, 10));        // straddles the right plane
  CHECK_FALSE(passes::sphere_in_frustum(cam, {half_w_at_800 + 50, 0, 0}, 10));  // entirely right of it
  CHECK_FALSE(passes::sphere_in_frustum(cam, {-half_w_at_800 - 50, 0, 0}, 10));
  CHECK_FALSE(passes::sphere_in_frustum(cam, {0, 0, 900}, 50));    // behind the eye
  CHECK_FALSE(passes::sphere_in_frustum(cam, {0, 0, 750}, 10));    // between the eye and the near plane (700)
  CHECK(passes::sphere_in_frustum(cam, {0, 0, 705}, 10));          // crosses the near plane
  CHECK_FALSE(passes::sphere_in_frustum(cam, {0, 0, 800 - 100000 - 50}, 10));  // beyond the far plane
  // The infinite far plane never culls for distance.
  const passes::EyeCamera inf = passes::eye_camera(s, *profile, optics::Eye::mono, optics::DepthMode::reversed_infinite);
  CHECK(passes::sphere_in_frustum(inf, {0, 0, 800 - 1e9}, 10));
}

TEST_CASE("a raster camera widened to the distortion target sees each ray where the distort pass looks for it") {
  // A point seen at viewport pixel v by the eye's own camera must be seen at rendered pixel (v − origin)·scale by
  // the camera of the distortion target (optics::distortion_target): the mapping the distort pass applies.
  Diagnostics d;
  auto profile = optics::load_profile("cardboard_v1", graph::default_config_dirs(), d);
  REQUIRE(profile);
  scene::Scene s = scene::make_preset("ee267");
  const Extent view = optics::eye_resolution(*profile);
  const optics::DistortionTarget t = optics::distortion_target(*profile, optics::lens_warp(*profile), optics::Eye::left);
  CHECK(t.x0 < 0);
  CHECK(t.x1 > view.width);
  CHECK(t.y0 < 0);
  CHECK(t.y1 > view.height);
  const passes::EyeCamera cam = passes::eye_camera(s, *profile, optics::Eye::left, optics::DepthMode::reversed);
  const passes::EyeCamera wide = passes::sub_camera(cam, view, t.x0, t.y0, t.x1, t.y1);
  auto pixel = [](const passes::EyeCamera& c, Extent size, glm::dvec3 world) {
    const glm::dvec4 clip = c.projection * c.view * glm::dvec4(world, 1.0);
    return glm::dvec2((clip.x / clip.w + 1) / 2 * size.width, (clip.y / clip.w + 1) / 2 * size.height);
  };
  double worst = 0;
  for (const glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(150, -80, -200), glm::dvec3(-300, 120, 100)}) {
    const glm::dvec2 v = pixel(cam, view, p), r = pixel(wide, t.size, p);
    const glm::dvec2 expected{(v.x - t.x0) * t.size.width / (t.x1 - t.x0), (v.y - t.y0) * t.size.height / (t.y1 - t.y0)};
    worst = std::max(worst, glm::length(r - expected));
  }
  INFO("max pixel difference " << worst);
  CHECK(worst < 1e-9);
}
