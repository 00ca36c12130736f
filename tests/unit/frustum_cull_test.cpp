// Objects outside an eye's frustum are not drawn: the bounding-sphere test of passes/raster/camera.hpp against
// hand-placed spheres.
#include <catch2/catch.hpp>

#include "graph/context.hpp"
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
