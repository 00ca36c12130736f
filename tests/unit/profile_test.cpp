// Display and headset profiles: every shipped profile loads with the sizes their sources give (docs/optics.md),
// and every profile error is reported at its FILE:LINE:COL (or its --set) naming the field.
#include <catch2/catch.hpp>

#include "core/yaml_util.hpp"
#include "optics/display.hpp"
#include "optics/profile.hpp"

using namespace vrg;
using namespace vrg::optics;

namespace {

const std::vector<std::string> kDirs{std::string(VRGRAPH_SOURCE_DIR) + "/configs"};

DisplayProfile shipped(const std::string& name) {
  Diagnostics d;
  std::optional<DisplayProfile> p = load_profile(name, kDirs, d);
  INFO(d.format());
  REQUIRE(p);
  REQUIRE(d.all().empty());
  return *p;
}

// All diagnostics of a profile given as text, formatted, so a test can look for its line.
std::string errors(const std::string& yaml, const std::vector<ProfileOverride>& overrides = {}) {
  Diagnostics d;
  const bool ok = parse_profile(yaml, "p.yaml", overrides, d).has_value();
  CHECK(ok == !d.has_errors());
  return d.format();
}

const char* kDesktop = "kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\nviewer_distance_mm: 600\n";
const char* kHeadset =
    "kind: headset\nresolution: [1920, 1080]\npanel_mm: [132.5, 74.5]\nfocal_length_mm: 40\nlens_to_panel_mm: 39\n"
    "eye_relief_mm: 18\n";

ProfileOverride set(const std::string& key, const std::string& value) {
  return {key, parse_yaml_value(value), {"--set display." + key + "=" + value, 0, 0}};
}

}  // namespace

TEST_CASE("every shipped profile loads without errors") {
  const std::vector<std::string> expected{"cardboard_v1", "desktop_1080p_600mm", "guenter_1080p_590mm",
                                          "laptop_13in_2560x1600_500mm", "monitor_27in_1080p_800mm", "retina_150x135deg", "rift_cv1",
                                          "rift_dk1", "rift_dk2", "viewmaster_ee267"};
  CHECK(profile_names(kDirs) == expected);
  for (const std::string& name : expected) {
    INFO(name);
    const DisplayProfile p = shipped(name);
    CHECK(p.name == name);
    CHECK(p.width_px > 0);
    CHECK(p.ipd_mm == 64);
  }
}

TEST_CASE("desktop profiles have the sizes their diagonals imply") {
  const DisplayProfile m27 = shipped("monitor_27in_1080p_800mm");
  CHECK(m27.width_mm == Approx(597.7265034).epsilon(1e-9));  // 25.4·27/sqrt(1 + (9/16)²)
  CHECK(m27.height_mm == Approx(336.2211581).epsilon(1e-9));
  CHECK(pixel_pitch_mm(m27) == Approx(0.3113159).epsilon(1e-6));
  CHECK(m27.viewer_distance_mm == 800);
  const DisplayProfile d24 = shipped("desktop_1080p_600mm");
  CHECK(d24.width_mm == Approx(531.3124474).epsilon(1e-9));  // 25.4·24/sqrt(1 + (9/16)²)
  CHECK(pixel_pitch_mm(d24) == Approx(0.2767252).epsilon(1e-6));
  const DisplayProfile laptop = shipped("laptop_13in_2560x1600_500mm");
  CHECK(laptop.width_mm == Approx(286.4707871).epsilon(1e-9));  // 25.4·13.3/sqrt(1 + (10/16)²)
  CHECK(laptop.height_mm == Approx(179.0442419).epsilon(1e-9));
  const DisplayProfile g = shipped("guenter_1080p_590mm");
  CHECK(g.width_mm == 510);
  CHECK(g.height_mm == Approx(286.875).epsilon(1e-15));  // 510·1080/1920
  CHECK(pixel_pitch_mm(g) == Approx(0.265625).epsilon(1e-15));
  CHECK(eye_resolution(g) == Extent{1920, 1080});
}

TEST_CASE("headset profiles carry the published panel lens and distortion values") {
  const DisplayProfile vm = shipped("viewmaster_ee267");
  CHECK(pixel_pitch_mm(vm) == Approx(132.5 / 1920).epsilon(1e-15));
  CHECK(vm.lens_separation_mm == 64);  // defaults to the IPD
  CHECK(vm.lens_diameter_mm == 34);
  CHECK(vm.distortion.model == "polynomial");
  CHECK(vm.distortion.coefficients == std::vector<double>{0.39, 0.14});
  const DisplayProfile dk1 = shipped("rift_dk1");
  CHECK(pixel_pitch_mm(dk1) == Approx(0.117).epsilon(1e-14));  // 149.76/1280
  CHECK(eye_resolution(dk1) == Extent{640, 800});
  CHECK(dk1.lens_separation_mm == 63.5);
  CHECK(dk1.lens_to_panel_mm + dk1.eye_relief_mm == 41);  // eye-to-panel (docs/distortion.md)
  CHECK(dk1.distortion.coefficients == std::vector<double>{1.003, -1.005, 0.403, 0.599});
  CHECK(dk1.distortion.aberration == std::array<double, 3>{0.985, 1.0, 1.015});
  const DisplayProfile cv1 = shipped("rift_cv1");
  CHECK(eye_resolution(cv1) == Extent{1080, 1200});
  CHECK(cv1.distortion.aberration == std::array<double, 3>{0.9952420, 1.0, 1.0008074});
  const DisplayProfile cb = shipped("cardboard_v1");
  CHECK(cb.lens_to_panel_mm == 42);
  CHECK(cb.lens_separation_mm == 60);
  CHECK(cb.distortion.coefficients == std::vector<double>{0.441, 0.156});
}

TEST_CASE("a profile is found by path as well as by name") {
  Diagnostics d;
  auto p = load_profile(kDirs[0] + "/headsets/rift_dk2.yaml", kDirs, d);
  REQUIRE(p);
  CHECK(p->name == "rift_dk2");
  CHECK(p->width_px == 1920);
  Diagnostics missing;
  CHECK_FALSE(load_profile("/nonexistent/x.yaml", kDirs, missing));
  CHECK(missing.format().find("/nonexistent/x.yaml: error: cannot read file") == 0);
}

TEST_CASE("an unknown profile name is reported where it was written with a did-you-mean and the list") {
  Diagnostics d;
  CHECK_FALSE(load_profile("desktop_1080p_60mm", kDirs, d, SourceLoc{"g.yaml", 2, 10}));
  CHECK(d.format() ==
        "g.yaml:2:10: error: unknown display profile 'desktop_1080p_60mm' (did you mean 'desktop_1080p_600mm'?); "
        "profiles: cardboard_v1, desktop_1080p_600mm, guenter_1080p_590mm, laptop_13in_2560x1600_500mm, "
        "monitor_27in_1080p_800mm, retina_150x135deg, rift_cv1, rift_dk1, rift_dk2, viewmaster_ee267\n");
}

TEST_CASE("each profile error is reported at its line and column naming the field") {
  struct Case {
    std::string yaml, message;
  };
  const std::string h = kHeadset;
  const Case cases[] = {
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\nviewer_distanse_mm: 600\n",
       "p.yaml:4:1: error: unknown key 'viewer_distanse_mm' in a desktop profile (did you mean 'viewer_distance_mm'?)"},
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\n",
       "p.yaml:1:1: error: missing field 'viewer_distance_mm': the distance from the eye to the screen, mm"},
      {"kind: desktop\nresolution: [1920, 1080]\nviewer_distance_mm: 600\n",
       "p.yaml:1:1: error: missing field 'diagonal_in': the screen size, as diagonal_in (inches) or width_mm"},
      {"resolution: [1920, 1080]\n", "p.yaml:1:1: error: missing field 'kind': desktop or headset"},
      {"kind: desktp\n", "p.yaml:1:7: error: kind must be desktop or headset, got 'desktp' (did you mean 'desktop'?)"},
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\nviewer_distance_mm: -5\n",
       "p.yaml:4:21: error: viewer_distance_mm must be positive, got -5"},
      {"kind: desktop\nresolution: [1920, 0]\ndiagonal_in: 24\nviewer_distance_mm: 600\n",
       "p.yaml:2:20: error: resolution entries must be whole numbers of pixels in 1..32768, got 0"},
      {"kind: desktop\nresolution: 1920\ndiagonal_in: 24\nviewer_distance_mm: 600\n",
       "p.yaml:2:13: error: resolution must be a list of 2 numbers, got a scalar"},
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\nwidth_mm: 500\nviewer_distance_mm: 600\n",
       "p.yaml:3:14: error: give either diagonal_in or width_mm (and height_mm), not both"},
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: big\nviewer_distance_mm: 600\n",
       "p.yaml:3:14: error: diagonal_in must be a finite number, got 'big'"},
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\nviewer_distance_mm: 600\nipd_mm: 700\n",
       "p.yaml:5:9: error: ipd_mm (700) is wider than the screen (531.312 mm)"},
      {"kind: desktop\nresolution: [1920, 1080]\ndiagonal_in: 24\nviewer_distance_mm: 600\nipd_mm: -1\n",
       "p.yaml:5:9: error: ipd_mm must not be negative, got -1"},
      {"- 1\n", "p.yaml:1:1: error: a display profile must be a mapping (kind, resolution, ...), got a list"},
      {"kind: headset\nresolution: [1920, 1080]\npanel_mm: [132.5, 0]\nfocal_length_mm: 40\nlens_to_panel_mm: 40\n"
       "eye_relief_mm: 18\n",
       "p.yaml:3:19: error: panel_mm entries must be positive, got 0"},
      {"kind: headset\nresolution: [1920, 1080]\npanel_mm: [132.5, 74.5]\nfocal_length_mm: 40\nlens_to_panel_mm: 40\n"
       "eye_relief_mm: 18\n",
       "p.yaml:5:19: error: lens_to_panel_mm (40) must be less than focal_length_mm (40): the virtual image would be "
       "at infinity"},
      {"kind: headset\nresolution: [1920, 1080]\npanel_mm: [132.5, 74.5]\nfocal_length_mm: 40\nlens_to_panel_mm: 39\n",
       "p.yaml:1:1: error: missing field 'eye_relief_mm': the eye-to-lens distance e_r, mm"},
      {h + "ipd_mm: 140\n", "p.yaml:7:9: error: ipd_mm (140) is wider than the panel (132.5 mm)"},
      {h + "lens_separation_mm: 133\n", "p.yaml:7:21: error: lens_separation_mm (133) is wider than the panel (132.5 mm)"},
      {"kind: headset\nresolution: [1921, 1080]\npanel_mm: [132.5, 74.5]\nfocal_length_mm: 40\nlens_to_panel_mm: 39\n"
       "eye_relief_mm: 18\n",
       "p.yaml:2:13: error: resolution width 1921 of a headset panel must be even: each eye sees half of it"},
      {h + "diagonal_in: 5\n", "p.yaml:7:1: error: unknown key 'diagonal_in' in a headset profile"},
      {h + "distortion: {model: polinomial, coefficients: [0.4]}\n",
       "p.yaml:7:21: error: unknown distortion model 'polinomial' (did you mean 'polynomial'?)"},
      {h + "distortion: {model: panotools, coefficients: [1, 0]}\n",
       "p.yaml:7:46: error: distortion.coefficients must be a list of 4 numbers, got 2 entries"},
      {h + "distortion: {model: polynomial, coefficients: [0.1, 0.1, 0.1, 0.1, 0.1]}\n",  // the shader has four terms
       "p.yaml:7:47: error: distortion coefficients: the polynomial model takes at most 4 (k1..k4), got 5"},
      {h + "distortion: {model: polynomial}\n",
       "p.yaml:7:13: error: missing field 'distortion.coefficients': [k1, k2, ...]"},
      {h + "distortion: {model: polynomial, coefficients: [0.4], aberation: [1, 1, 1]}\n",
       "p.yaml:7:54: error: unknown key 'aberation' in 'distortion' (did you mean 'aberration'?)"},
      {h + "distortion: {model: none, coefficients: [0.4]}\n",
       "p.yaml:7:41: error: distortion model 'none' takes no coefficients"},
      {h + "distortion: {model: polynomial, coefficients: [0.4], aberration: [1, 0, 1]}\n",
       "p.yaml:7:70: error: distortion.aberration entries must be positive, got 0"},
      {h + "distortion: 3\n", "p.yaml:7:13: error: distortion must be a mapping {model, coefficients, aberration}"},
      {"kind: [headset]\n", "p.yaml:1:7: error: kind must be a name, got a list"},
  };
  for (const Case& c : cases) {
    INFO(c.yaml);
    const std::string all = errors(c.yaml);
    INFO(all);
    CHECK(all.find(c.message) != std::string::npos);
  }
}

TEST_CASE("a profile collects every error instead of stopping at the first") {
  const std::string all = errors("kind: desktop\nresolution: [0, 1080]\ndiagonal_in: -3\nviewer_distance_mm: 0\n"
                                 "colour: red\n");
  CHECK(all ==
        "p.yaml:2:14: error: resolution entries must be whole numbers of pixels in 1..32768, got 0\n"
        "p.yaml:3:14: error: diagonal_in must be positive, got -3\n"
        "p.yaml:4:21: error: viewer_distance_mm must be positive, got 0\n"
        "p.yaml:5:1: error: unknown key 'colour' in a desktop profile; expected one of: kind, description, resolution, "
        "diagonal_in, width_mm, height_mm, viewer_distance_mm, ipd_mm\n");
}

TEST_CASE("display overrides are applied before validation and their errors point at the --set") {
  Diagnostics d;
  auto p = parse_profile(kDesktop, "p.yaml", {set("ipd_mm", "70"), set("viewer_distance_mm", "450")}, d);
  REQUIRE(p);
  CHECK(p->ipd_mm == 70);
  CHECK(p->viewer_distance_mm == 450);
  CHECK(errors(kDesktop, {set("ipd_mm", "700")}) ==
        "--set display.ipd_mm=700: error: ipd_mm (700) is wider than the screen (531.312 mm)\n");
  CHECK(errors(kDesktop, {set("viewer_distance_mm", "-1")}) ==
        "--set display.viewer_distance_mm=-1: error: viewer_distance_mm must be positive, got -1\n");
  CHECK(errors(kDesktop, {set("resolution", "[1920, x]")}) ==
        "--set display.resolution=[1920, x]: error: resolution[1] must be a finite number, got 'x'\n");
  CHECK(errors(kDesktop, {set("ipd_nm", "60")}).find("--set display.ipd_nm=60: error: unknown display profile field 'ipd_nm' "
                                                   "(did you mean 'ipd_mm'?)") == 0);
  CHECK(errors(kHeadset, {set("lens_to_panel_mm", "41")}) ==
        "--set display.lens_to_panel_mm=41: error: lens_to_panel_mm (41) must be less than focal_length_mm (40): the "
        "lens would form a real image, not a magnified virtual one\n");
  CHECK(errors(kHeadset, {set("distortion.model", "panotool")})
            .find("--set display.distortion.model=panotool: error: unknown distortion model 'panotool' (did you mean "
                  "'panotools'?)") == 0);
  CHECK(errors(kHeadset, {set("distortion.modle", "none")})
            .find("--set display.distortion.modle=none: error: unknown distortion field 'modle' (did you mean "
                  "'model'?)") == 0);
  CHECK(errors(kHeadset, {set("ipd_mm.x", "1")}) ==
        "--set display.ipd_mm.x=1: error: display profile field 'ipd_mm' has no sub-fields: use --set "
        "display.ipd_mm=VALUE\n");
  Diagnostics dist;
  auto hp = parse_profile(kHeadset, "p.yaml", {set("distortion.model", "polynomial"), set("distortion.coefficients", "[0.3, 0.1]")}, dist);
  REQUIRE(hp);
  CHECK(hp->distortion.coefficients == std::vector<double>{0.3, 0.1});
}
