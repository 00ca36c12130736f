// Prints what a profile implies, every number from engine/optics (no formula is written here).
#include "cmd_optics.hpp"

#include <filesystem>
#include <cstdio>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/diagnostics.hpp"
#include "core/json_text.hpp"
#include "core/printable.hpp"
#include "core/text.hpp"
#include "core/yaml_util.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/hmd.hpp"
#include "optics/profile.hpp"
#include "optics/stereo.hpp"

namespace vrg::tool {
namespace {

using namespace vrg::optics;

// The near plane at which frustum extents are quoted; the angles do not depend on it.
constexpr double kNearMm = 100.0;

std::vector<ProfileOverride> parse_sets(const std::vector<std::string>& sets, Diagnostics& diag) {
  std::vector<ProfileOverride> out;
  std::map<std::string, std::string> first_set;  // KEY -> the --set that gave it
  for (const std::string& text : sets) {
    const SourceLoc loc{"--set " + text, 0, 0};
    const size_t eq = text.find('=');
    std::string key = eq == std::string::npos ? "" : text.substr(0, eq);
    if (key.rfind("display.", 0) == 0) key = key.substr(8);
    if (key.empty()) {
      diag.error(loc, "expected --set display.KEY=VALUE (or KEY=VALUE)");
      continue;
    }
    if (auto [it, fresh] = first_set.emplace(key, text); !fresh) {
      diag.error(loc, "'" + key + "' is set twice: by --set " + it->second + " and by --set " + text);
      continue;
    }
    const int errors_before = diag.error_count();
    const YAML::Node value = parse_yaml_value(text.substr(eq + 1), loc, diag);
    if (diag.error_count() == errors_before) out.push_back({key, value, loc});
  }
  return out;
}

struct EyeFacts {
  Frustum frustum;
  FieldOfView fov;
  glm::dvec2 center;
};

EyeFacts eye_facts(const DisplayProfile& p, Eye eye) {
  const Frustum f = eye_frustum(p, eye, kNearMm);
  return {f, field_of_view(f), lens_center_uv(p, eye)};
}

nlohmann::json fov_json(const FieldOfView& f) {
  return {{"left", f.left_deg}, {"right", f.right_deg}, {"top", f.top_deg}, {"bottom", f.bottom_deg}};
}

std::string fov_string(const FieldOfView& f) {
  return "left " + fixed(f.left_deg, 2) + ", right " + fixed(f.right_deg, 2) + ", top " + fixed(f.top_deg, 2) +
         ", bottom " + fixed(f.bottom_deg, 2) + " deg";
}

nlohmann::json eye_json(const EyeFacts& e) {
  return {{"frustum_mm", {{"left", e.frustum.left}, {"right", e.frustum.right}, {"bottom", e.frustum.bottom},
                          {"top", e.frustum.top}, {"near", e.frustum.near}}},
          {"fov_deg", fov_json(e.fov)},
          {"center_uv", {e.center.x, e.center.y}}};
}

void print_eye(const char* name, const EyeFacts& e, const char* center_name) {
  std::printf("%s eye:\n", name);
  std::printf("  field of view:      %s\n", fov_string(e.fov).c_str());
  std::printf("  frustum at near %s mm: left %s, right %s, bottom %s, top %s mm\n", fixed(kNearMm, 0).c_str(),
              fixed(e.frustum.left, 3).c_str(), fixed(e.frustum.right, 3).c_str(), fixed(e.frustum.bottom, 3).c_str(),
              fixed(e.frustum.top, 3).c_str());
  std::printf("  %s: u %s, v %s\n", center_name, fixed(e.center.x, 4).c_str(), fixed(e.center.y, 4).c_str());
}

}  // namespace

int cmd_optics(const std::string& profile, const std::vector<std::string>& sets, bool json,
               const std::vector<std::string>& config_dirs) {
  Diagnostics diag;
  const std::vector<ProfileOverride> overrides = parse_sets(sets, diag);
  std::optional<DisplayProfile> p = load_profile(profile, config_dirs, overrides, diag);
  if (!p || diag.has_errors()) throw InputError(diag);
  const bool hmd = p->kind == DisplayKind::headset;
  const Extent eye_res = eye_resolution(*p);
  const double pitch = pixel_pitch_mm(*p);
  const PixelView view = pixel_view(*p);
  const double va = pixel_visual_angle_deg(view.pitch_mm, view.distance_mm);
  const double mar = display_mar_deg(view.pitch_mm, view.distance_mm);
  const EyeFacts left = eye_facts(*p, Eye::left), right = eye_facts(*p, Eye::right);
  std::optional<Magnifier> mag;
  if (hmd) mag = thin_lens_magnifier(p->focal_length_mm, p->lens_to_panel_mm, p->eye_relief_mm);
  // One rendered pixel per panel pixel at the lens centre after the distortion pre-warp (docs/distortion.md).
  std::optional<Extent> render_left, render_right;
  std::optional<FieldOfView> target_left, target_right;  // the field of a raster pass with target: distortion
  if (hmd && p->distortion.model != "none") {
    const LensWarp w = lens_warp(*p);
    render_left = render_size_for_distortion(*p, w, Eye::left);
    render_right = render_size_for_distortion(*p, w, Eye::right);
    auto field = [&](Eye eye, const EyeFacts& e) {
      const DistortionTarget t = distortion_target(*p, w, eye);
      return field_of_view(sub_frustum(e.frustum, eye_res, t.x0, t.y0, t.x1, t.y1));
    };
    target_left = field(Eye::left, left);
    target_right = field(Eye::right, right);
  }

  if (json) {
    nlohmann::json j = {{"profile", p->name}, {"path", p->path}, {"kind", display_kind_name(p->kind)},
                        {"resolution", {p->width_px, p->height_px}}, {"eye_resolution", {eye_res.width, eye_res.height}},
                        {"size_mm", {p->width_mm, p->height_mm}}, {"ipd_mm", p->ipd_mm},
                        {"pixel_pitch_mm", pitch}, {"viewing_distance_mm", view.distance_mm},
                        {"pixel_visual_angle_deg", va}, {"display_mar_deg", mar}, {"near_mm", kNearMm},
                        {"eyes", {{"left", eye_json(left)}, {"right", eye_json(right)}}}};
    if (mag)
      j["magnifier"] = {{"magnification", mag->magnification}, {"image_distance_mm", mag->image_distance_mm},
                        {"eye_to_image_mm", mag->eye_to_image_mm}, {"lens_separation_mm", p->lens_separation_mm}};
    if (hmd) j["distortion"] = {{"model", p->distortion.model}, {"coefficients", p->distortion.coefficients},
                                {"aberration", p->distortion.aberration}};
    if (render_left) {
      j["render_size_for_distortion"] = {{"left", {render_left->width, render_left->height}},
                                         {"right", {render_right->width, render_right->height}}};
      j["render_target_fov_deg"] = {{"left", fov_json(*target_left)}, {"right", fov_json(*target_right)}};
    }
    std::printf("%s\n", json_text(j).c_str());
    return 0;
  }
  // Relative to the working folder where that is shorter: the README shows what a user in the checkout sees.
  std::printf("profile:            %s (%s)\n", printable(p->name).c_str(),
              printable(std::filesystem::proximate(p->path).string()).c_str());
  std::printf("kind:               %s\n", display_kind_name(p->kind));
  std::printf("resolution:         %s (per eye %s)\n", extent_string({p->width_px, p->height_px}).c_str(),
              extent_string(eye_res).c_str());
  std::printf("size:               %s x %s mm\n", fixed(p->width_mm, 2).c_str(), fixed(p->height_mm, 2).c_str());
  std::printf("ipd:                %s mm\n", fixed(p->ipd_mm, 2).c_str());
  std::printf("pixel pitch:        %s mm\n", fixed(pitch, 5).c_str());
  if (mag) {
    std::printf("magnification:      %s (lens f %s mm, panel at %s mm, eye relief %s mm)\n",
                fixed(mag->magnification, 4).c_str(), fixed(p->focal_length_mm, 2).c_str(),
                fixed(p->lens_to_panel_mm, 2).c_str(), fixed(p->eye_relief_mm, 2).c_str());
    std::printf("virtual image:      %s mm from the lens, %s mm from the eye\n", fixed(mag->image_distance_mm, 2).c_str(),
                fixed(mag->eye_to_image_mm, 2).c_str());
  }
  std::printf("pixel visual angle: %s deg (%s arcmin, on axis at %s mm%s)\n", fixed(va, 5).c_str(),
              fixed(va * 60, 3).c_str(), fixed(view.distance_mm, 1).c_str(), hmd ? ", magnified" : "");
  std::printf("display MAR:        %s deg (2 px per cycle)\n", fixed(mar, 5).c_str());
  const char* center = hmd ? "lens centre in the eye's viewport" : "eye axis on the screen";
  print_eye("left", left, center);
  print_eye("right", right, center);
  if (hmd && p->distortion.model != "none") {
    std::vector<std::string> k;
    for (double c : p->distortion.coefficients) k.push_back(fixed(c, 4));
    std::printf("distortion:         %s [%s], aberration [%s, %s, %s]\n", p->distortion.model.c_str(),
                join(k, ", ").c_str(), fixed(p->distortion.aberration[0], 5).c_str(),
                fixed(p->distortion.aberration[1], 5).c_str(), fixed(p->distortion.aberration[2], 5).c_str());
  }
  if (render_left) {
    std::printf("render target:      left %s, right %s (one rendered pixel per panel pixel at the lens centre)\n",
                extent_string(*render_left).c_str(), extent_string(*render_right).c_str());
    std::printf("  its field, left:   %s\n", fov_string(*target_left).c_str());
    std::printf("  its field, right:  %s\n", fov_string(*target_right).c_str());
    std::printf("  (raster and distort passes with target: distortion render and read it)\n");
  }
  return 0;
}

}  // namespace vrg::tool
