// The scene the renderer draws: teapots, point lights, a camera and the shading model (docs/shading.md). Units mm.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <yaml-cpp/yaml.h>

#include "core/diagnostics.hpp"

namespace vrg::scene {

// Phong: normals interpolated, Blinn-Phong per fragment; Gouraud: per vertex, colors interpolated; flat: one
// normal per triangle (docs/shading.md).
enum class Shading { phong, gouraud, flat };

// Blinn-Phong coefficients per color channel: I = k_e + k_a·I_a + Σ att·(k_d·max(0, N·L) + k_s·max(0, N·H)^s)·I_l.
struct Material {
  glm::dvec3 ambient, diffuse, specular;
  double shininess;
  glm::dvec3 emission{0};
};

// att = 1/(kc + kl·dist + kq·dist²), dist in mm.
struct PointLight {
  glm::dvec3 position;
  glm::dvec3 color{1};
  double kc = 1, kl = 0, kq = 0;
};

// A teapot (the only model): the mesh's origin, the centre of its base, goes to `position`.
// A teapot, or a backdrop: a square 4 m across facing +z through `position`, behind the scene, so every pixel of the
// view is shaded (foveation's savings are in pixels; an empty background costs nothing to shade).
enum class Shape { teapot, backdrop };

struct Object {
  Shape shape = Shape::teapot;
  glm::dvec3 position;
  double spin_deg_per_s = 0;
  glm::dvec3 spin_axis{0, 1, 0};
  double scale = 1;
  Material material;
};

// The head's pose before stereo offsets (docs/stereo.md adds ±IPD/2); the field of view comes from the display.
struct Camera {
  glm::dvec3 eye, target, up{0, 1, 0};
  double near_mm, far_mm;
};

struct Scene {
  std::string preset;
  std::vector<Object> objects;
  std::vector<PointLight> lights;
  glm::dvec3 ambient_light{1};
  Camera camera;
  Shading shading = Shading::phong;
  int tessellation = 16;           // patch subdivision level, 1..64
  bool tessellation_auto = false;  // choose per object with auto_tessellation instead
  double frame_time_s = 1.0 / 60.0;
  // Octaves of a procedural value-noise texture modulating each teapot's diffuse color, evaluated per fragment:
  // a knob for how heavy each shaded pixel is (0: plain Blinn-Phong), so foveation's speedup can be measured
  // against the cost per pixel.
  int shading_cost = 0;
  double backdrop_z_mm = -300;  // where `backdrop: true` puts the backdrop (behind the preset's objects)
};

// ee267: EE267's demo scene with the numbers of docs/shading.md. single: one teapot filling a 16:9 view of 30°
// vertical field (see presets.cpp for the numbers).
Scene make_preset(const std::string& name);  // throws vrg::InputError for an unknown name
std::vector<std::string> preset_names();

// `--set scene.KEY=VALUE`, split by the graph's override reader (loc names the --set text).
struct SceneOverride {
  std::string key;
  YAML::Node value;
  SourceLoc loc;
};

// Reads the graph's `scene:` mapping: preset (required), shading (phong|gouraud|flat), tessellation (1..64 or
// 'auto'), spin (degrees per second for every object), frame_time_s (> 0). Overrides replace the file's values
// before anything is checked. Every problem goes to diag at its location; nullopt if there was any.
std::optional<Scene> read_scene(const YAML::Node& node, const std::string& file,
                                const std::vector<SceneOverride>& overrides, Diagnostics& diag);

// translate(position) · rotate(spin_deg_per_s · frame · frame_time_s, spin_axis) · scale: a function of the
// frame index alone, so a rendered sequence is reproducible whatever the wall-clock timing.
glm::dmat4 object_model(const Object& o, long long frame, double frame_time_s);

// The tessellation level that keeps triangle edges near target_px on screen. The object (bounding radius r at
// view distance d) projects to about D = 2·r·f_px/d pixels (pinhole, f_px = image_height_px / (2·tan(vfov/2)));
// a teapot patch spans about a quarter of its width, D/4; a level-L patch has edges of about D/(4·L) px, so
// L = clamp(ceil(D / (4·target_px)), 1, 64). An eye inside the bounding sphere gets 64.
int auto_tessellation(double bounding_radius_mm, double view_distance_mm, double focal_px, double target_px = 4.0);

// A fixed tessellation level for an image rendered at 1/sampling_factor of the display's linear resolution (a
// foveation layer, docs/foveation.md): level / s rounded, at least 1, so its triangle edges span as many of the
// layer's pixels as the level's edges span display pixels. A factor of 1 keeps the level.
int layer_tessellation(int level, double sampling_factor);

}  // namespace vrg::scene
