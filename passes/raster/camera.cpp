#include "passes/raster/camera.hpp"

#include <algorithm>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "optics/display.hpp"
#include "optics/distortion.hpp"

namespace vrg::passes {

EyeCamera eye_camera(const scene::Scene& s, const optics::DisplayProfile& display, optics::Eye eye,
                     optics::DepthMode depth) {
  EyeCamera c;
  const glm::dmat4 head = optics::look_at(s.camera.eye, s.camera.target, s.camera.up);
  c.view = optics::eye_view(head, eye, display.ipd_mm);
  c.rest_head_view = head;
  c.eye = eye;
  c.ipd_mm = display.ipd_mm;
  c.near_mm = s.camera.near_mm;
  c.far_mm = s.camera.far_mm;
  c.depth = depth;
  c.frustum = optics::eye_frustum(display, eye, c.near_mm);
  c.projection = optics::vulkan_projection(c.frustum, c.far_mm, depth);
  c.eye_world = glm::dvec3(glm::inverse(c.view)[3]);
  return c;
}

EyeCamera with_head_pose(const EyeCamera& rest, const optics::HeadPose& pose) {
  EyeCamera c = rest;
  c.view = optics::eye_view(optics::head_view(rest.rest_head_view, pose), rest.eye, rest.ipd_mm);
  c.eye_world = glm::dvec3(glm::inverse(c.view)[3]);
  return c;
}

bool sphere_in_frustum(const EyeCamera& cam, const glm::dvec3& centre, double radius_mm) {
  const glm::dvec3 p = glm::dvec3(cam.view * glm::dvec4(centre, 1.0));
  const optics::Frustum& f = cam.frustum;
  const double n = f.near;
  // Inward normals of the four side planes through the eye (they contain the near-plane edges).
  const glm::dvec3 normals[] = {{n, 0, f.left}, {-n, 0, -f.right}, {0, n, f.bottom}, {0, -n, -f.top}};
  for (const glm::dvec3& normal : normals)
    if (glm::dot(glm::normalize(normal), p) < -radius_mm) return false;
  if (-p.z < n - radius_mm) return false;
  if (cam.depth != optics::DepthMode::reversed_infinite && -p.z > cam.far_mm + radius_mm) return false;
  return true;
}

EyeCamera sub_camera(const EyeCamera& full, vrg::Extent display, double x0, double y0, double x1, double y1) {
  EyeCamera c = full;
  c.frustum = optics::sub_frustum(full.frustum, display, x0, y0, x1, y1);
  c.projection = optics::vulkan_projection(c.frustum, c.far_mm, c.depth);
  return c;
}

namespace {
constexpr int kDepthPrepassMinOctaves = 8;  // not yet measured on a GPU: docs/shading.md
constexpr int kDeferredMinOctaves = 64;     // measured on lavapipe: docs/shading.md, "Deferred shading"

std::string choice_or_auto(const graph::ParamSet& params, const std::string& name) {
  return params.has(name) ? params.choice(name) : "auto";
}
scene::Shading pass_shading(const graph::ParamSet& params, const scene::Scene& scene) {
  return params.has("shading") ? parse_shading(params.choice("shading")) : scene.shading;
}
}  // namespace

scene::Scene pass_scene(const graph::PlannedPass& pass, const graph::Plan& plan) {
  scene::Scene s = *plan.scene;
  if (pass.params.has("shading")) s.shading = parse_shading(pass.params.choice("shading"));
  return s;
}

EyeCamera pass_camera(const graph::PlannedPass& pass, const graph::Plan& plan, const scene::Scene& s) {
  const optics::DisplayProfile& display = *plan.display_profile;
  const optics::Eye eye = parse_eye(pass.params.choice("eye"));
  EyeCamera cam = eye_camera(s, display, eye, parse_depth_mode(pass.params.choice("depth")));
  if (!on_distortion_target(pass.params)) return cam;
  cam.frustum = target_frustum(pass.params, display, eye, cam.frustum);
  cam.projection = optics::vulkan_projection(cam.frustum, cam.far_mm, cam.depth);
  return cam;
}

graph::ParamSpec eye_param(const std::string& description) {
  return {"eye", graph::ParamType::choice, "", 0, 0, graph::ParamValue{std::string("mono")}, "", description,
          {"mono", "left", "right"}};
}

graph::ParamSpec shading_param() {
  return {"shading", graph::ParamType::choice, "", 0, 0, std::nullopt, "the scene's", "phong, gouraud or flat",
          {"phong", "gouraud", "flat"}};
}

graph::ParamSpec depth_param(const std::string& description) {
  return {"depth", graph::ParamType::choice, "", 0, 0, graph::ParamValue{std::string("reversed")}, "", description,
          optics::depth_mode_names()};
}

graph::ParamSpec depth_prepass_param() {
  return {"depth_prepass", graph::ParamType::choice, "", 0, 0, graph::ParamValue{std::string("auto")}, "",
          "draw depth alone first, then shade each pixel once: auto (on where the scene's fragments are costly), on, "
          "off",
          {"auto", "on", "off"}};
}

graph::ParamSpec deferred_param(bool layers) {
  return {"deferred", graph::ParamType::choice, "", 0, 0, graph::ParamValue{std::string("auto")}, "",
          layers ? "shade each layer from a G-buffer, each pixel once: auto (on for phong or flat shading of a scene "
                   "with a backdrop and 64 or more octaves), on, off"
                 : "shade from a G-buffer, each pixel once: auto (off: a full render gains nothing from it, "
                   "docs/shading.md), on, off",
          {"auto", "on", "off"}};
}

bool deferred_shading(const graph::ParamSet& params, const scene::Scene& scene, bool layers) {
  const std::string choice = choice_or_auto(params, "deferred");
  // Gouraud shades in the vertex shader: there is nothing per pixel to defer.
  if (pass_shading(params, scene) == scene::Shading::gouraud) return false;
  if (choice != "auto") return choice == "on";
  // The shading step pays for every pixel it covers, drawn or not (lavapipe runs both sides of a branch), so it
  // pays only where a backdrop covers every pixel, the texture is costly and small triangles are a large share of
  // the pixels (the fovea's square around the objects looked at).
  const bool covered = std::any_of(scene.objects.begin(), scene.objects.end(),
                                   [](const scene::Object& o) { return o.shape == scene::Shape::backdrop; });
  return layers && choice_or_auto(params, "depth_prepass") != "on" && covered &&
         scene.shading_cost >= kDeferredMinOctaves;
}

ShadingPath shading_path(const graph::ParamSet& params, const scene::Scene& scene, bool cpu_device, bool layers) {
  if (deferred_shading(params, scene, layers)) return ShadingPath::deferred;
  const std::string choice = choice_or_auto(params, "depth_prepass");
  if (choice != "auto") return choice == "on" ? ShadingPath::prepass : ShadingPath::forward;
  if (cpu_device) return ShadingPath::forward;
  // On a GPU: Gouraud shades in the vertex shader, so its fragments cost nothing to repeat; otherwise the
  // procedural texture's octaves are the fragment cost (docs/shading.md, "Depth prepass").
  const bool costly = pass_shading(params, scene) != scene::Shading::gouraud && scene.shading_cost >= kDepthPrepassMinOctaves;
  return costly ? ShadingPath::prepass : ShadingPath::forward;
}

std::vector<std::string> shading_path_errors(const graph::ParamSet& params, const scene::Scene& scene) {
  std::vector<std::string> errors;
  const std::string deferred = choice_or_auto(params, "deferred");
  if (deferred == "on" && choice_or_auto(params, "depth_prepass") == "on")
    errors.push_back("'deferred: on' and 'depth_prepass: on' both shade each pixel once; choose one");
  if (deferred == "on" && pass_shading(params, scene) == scene::Shading::gouraud)
    errors.push_back("'deferred: on' needs per-pixel shading (phong or flat); gouraud shades at the vertices");
  return errors;
}

graph::ParamSpec target_param(const std::string& description) {
  return {"target", graph::ParamType::choice, "", 0, 0, graph::ParamValue{std::string("viewport")}, "",
          description.empty()
              ? "viewport: the eye's field; distortion: the wider field a distort pass samples, at the size that keeps "
                "one rendered pixel per panel pixel at the lens centre (vrgraph optics; the viewport itself for a "
                "display without a lens)"
              : description,
          {"viewport", "distortion"}};
}

bool on_distortion_target(const graph::ParamSet& params) {
  return params.has("target") && params.choice("target") == "distortion";
}

vrg::Extent target_size(const graph::ParamSet& params, const optics::DisplayProfile* profile, vrg::Extent fallback) {
  if (!on_distortion_target(params) || !profile) return fallback;
  return optics::distortion_target(*profile, optics::lens_warp(*profile), parse_eye(params.choice("eye"))).size;
}

optics::Frustum target_frustum(const graph::ParamSet& params, const optics::DisplayProfile& display, optics::Eye eye,
                               const optics::Frustum& f) {
  if (!on_distortion_target(params)) return f;
  const optics::DistortionTarget t = optics::distortion_target(display, optics::lens_warp(display), eye);
  return optics::sub_frustum(f, optics::eye_resolution(display), t.x0, t.y0, t.x1, t.y1);
}

std::array<float, 4> target_tan_bounds(const graph::ParamSet& params, const optics::DisplayProfile& display,
                                       optics::Eye eye) {
  // The angles do not depend on the near distance: any will do.
  const optics::Frustum f = target_frustum(params, display, eye, optics::eye_frustum(display, eye, 1.0));
  return {float(f.left / f.near), float(f.right / f.near), float(f.bottom / f.near), float(f.top / f.near)};
}

scene::Shading parse_shading(const std::string& name) {
  if (name == "gouraud") return scene::Shading::gouraud;
  if (name == "flat") return scene::Shading::flat;
  if (name == "phong") return scene::Shading::phong;
  throw std::logic_error("unknown shading '" + name + "'");
}

int eye_index(const graph::ParamSet& params) { return params.has("eye") && params.choice("eye") == "right" ? 1 : 0; }

optics::Eye parse_eye(const std::string& name) {
  if (name == "left") return optics::Eye::left;
  if (name == "right") return optics::Eye::right;
  if (name == "mono") return optics::Eye::mono;
  throw std::logic_error("unknown eye '" + name + "'");
}

optics::DepthMode parse_depth_mode(const std::string& name) {
  if (const auto m = optics::parse_depth_mode(name)) return *m;
  throw std::logic_error("unknown depth mapping '" + name + "'");
}

}  // namespace vrg::passes
