// The camera of one eye for a raster pass: the scene's viewer, the display profile's frustum (docs/stereo.md,
// desktop and headset), and the Vulkan projection of the chosen depth mapping. Shared by the pass and its tests.
#pragma once

#include <array>

#include <glm/glm.hpp>

#include "core/format.hpp"
#include "graph/pass_schema.hpp"
#include "graph/plan.hpp"

#include "optics/head_pose.hpp"
#include "optics/profile.hpp"
#include "optics/projection.hpp"
#include "optics/stereo.hpp"
#include "scene/scene.hpp"

namespace vrg::passes {

struct EyeCamera {
  glm::dmat4 view;        // world to eye
  glm::dmat4 projection;  // eye to Vulkan clip space
  optics::Frustum frustum;
  glm::dvec3 eye_world;
  double near_mm, far_mm;
  optics::DepthMode depth;
  // What the view is made of, so a frame can move the head: the scene viewer's rest view, the eye and its offset.
  glm::dmat4 rest_head_view{1.0};
  optics::Eye eye = optics::Eye::mono;
  double ipd_mm = 0;
};

EyeCamera eye_camera(const scene::Scene& s, const optics::DisplayProfile& display, optics::Eye eye,
                     optics::DepthMode depth);

// The same eye with the head moved by `pose` (docs/live.md): the eye offset composed with the posed head view.
// Frustum and projection are the eye's own and do not change.
EyeCamera with_head_pose(const EyeCamera& rest, const optics::HeadPose& pose);

// Whether a sphere (world centre, radius) can touch the eye's view frustum; objects that cannot are not drawn.
bool sphere_in_frustum(const EyeCamera& cam, const glm::dvec3& centre, double radius_mm);

// The camera of a sub-rectangle [x0, x1) x [y0, y1) of a `display`-sized image seen through `full`: the same eye,
// an off-axis sub-frustum, so each pixel of a render of the rectangle at its own size has the ray of that display
// pixel (a foveation layer, docs/foveation.md).
// The rectangle may reach outside the display (a render target that widens the field for lens distortion).
EyeCamera sub_camera(const EyeCamera& full, vrg::Extent display, double x0, double y0, double x1, double y1);

// The scene a drawing pass renders (the graph's, with the pass's `shading` parameter if given) and the camera of
// its `eye` and `depth` parameters: shared by raster and foveated_raster. With `target: distortion` the camera
// widens to the field the distort pass samples (optics::distortion_target).
scene::Scene pass_scene(const graph::PlannedPass& pass, const graph::Plan& plan);
EyeCamera pass_camera(const graph::PlannedPass& pass, const graph::Plan& plan, const scene::Scene& s);

// The parameters the drawing passes share, parsed by parse_eye, parse_shading and parse_depth_mode below.
graph::ParamSpec eye_param(const std::string& description = "mono, left or right eye");
graph::ParamSpec shading_param();
graph::ParamSpec depth_param(const std::string& description);
// How a renderer shades (docs/shading.md): forward, optionally after a depth prepass (depth alone first, then only
// the fragments whose depth equals it are shaded), or deferred (the draw writes a G-buffer of positions and
// normals, and a compute step shades each pixel of it once, whatever the size of the triangles that cover it).
enum class ShadingPath { forward, prepass, deferred };

// How a drawing pass shades (SceneRenderer's ShadingPath), from its `deferred` and `depth_prepass` parameters,
// auto by default:
// - deferred (a G-buffer, then a compute step that shades each pixel once) where the fragments are costly, cover the
//   image and include many small triangles: the layers of a foveated render (`layers`: a foveation layer's square
//   holds the objects the gaze rests on) with Phong or flat shading, a backdrop and at least 64 octaves of
//   procedural texture. A full render is not deferred by auto: its small triangles are a few percent of its pixels.
//   It is decided when the graph is compiled (it adds a step), from the scene and the parameters alone.
// - otherwise a depth prepass where shading each pixel once repays drawing the geometry twice: never on a CPU
//   device (lavapipe already rejects hidden fragments before shading them), on a GPU for costly fragments.
// docs/shading.md has the measurements.
graph::ParamSpec depth_prepass_param();
graph::ParamSpec deferred_param(bool layers);
bool deferred_shading(const graph::ParamSet& params, const scene::Scene& scene, bool layers);
ShadingPath shading_path(const graph::ParamSet& params, const scene::Scene& scene, bool cpu_device, bool layers);
// The errors of a pass's `deferred` and `depth_prepass` choices for its scene (empty when they agree).
std::vector<std::string> shading_path_errors(const graph::ParamSet& params, const scene::Scene& scene);

// The `target` parameter (viewport | distortion) of the passes that draw or read an eye image: `description`
// says what it means for the pass, the default is the drawing passes'.
graph::ParamSpec target_param(const std::string& description = "");
// Whether the pass's image is the distortion render target (optics::distortion_target).
bool on_distortion_target(const graph::ParamSet& params);
// The image size that implies: the distortion target's for `distortion`, else `fallback`.
vrg::Extent target_size(const graph::ParamSet& params, const optics::DisplayProfile* profile, vrg::Extent fallback);
// The frustum of that image: the eye's `f`, or for `distortion` the wider field of the target.
optics::Frustum target_frustum(const graph::ParamSet& params, const optics::DisplayProfile& display, optics::Eye eye,
                               const optics::Frustum& f);
// That image's tan-angle bounds (left, right, bottom, top over the near distance), as shaders take them.
std::array<float, 4> target_tan_bounds(const graph::ParamSet& params, const optics::DisplayProfile& display,
                                       optics::Eye eye);

optics::Eye parse_eye(const std::string& name);
// Which of a frame's gazes (graph::FrameInputs::gaze) a pass with an `eye` parameter follows: 1 for the right eye,
// else 0 (left or mono).
int eye_index(const graph::ParamSet& params);
scene::Shading parse_shading(const std::string& name);
optics::DepthMode parse_depth_mode(const std::string& name);

}  // namespace vrg::passes
