// Validation of one profile's YAML: every problem is collected at FILE:LINE:COL (or at its --set) naming the field.
#include <algorithm>
#include <functional>

#include "core/spelling.hpp"
#include "core/yaml_util.hpp"
#include "optics/display.hpp"
#include "optics/distortion.hpp"
#include "optics/hmd.hpp"
#include "optics/profile_detail.hpp"
#include "core/text.hpp"

namespace vrg::optics {
namespace detail {

std::vector<std::string> profile_keys(std::optional<DisplayKind> kind) {
  std::vector<std::string> desktop{"kind", "description", "resolution", "diagonal_in", "width_mm", "height_mm",
                                   "viewer_distance_mm", "ipd_mm"};
  std::vector<std::string> headset{"kind", "description", "resolution", "panel_mm", "focal_length_mm",
                                   "lens_to_panel_mm", "eye_relief_mm", "ipd_mm", "lens_separation_mm",
                                   "lens_diameter_mm", "distortion"};
  if (kind == DisplayKind::desktop) return desktop;
  if (kind == DisplayKind::headset) return headset;
  for (const std::string& k : headset)
    if (std::find(desktop.begin(), desktop.end(), k) == desktop.end()) desktop.push_back(k);
  return desktop;
}

const std::vector<std::string>& distortion_keys() {
  static const std::vector<std::string> keys{"model", "coefficients", "aberration"};
  return keys;
}

std::optional<DisplayKind> parse_kind(const std::string& text) {
  if (text == "desktop") return DisplayKind::desktop;
  if (text == "headset") return DisplayKind::headset;
  return std::nullopt;
}

}  // namespace detail

const char* display_kind_name(DisplayKind k) { return k == DisplayKind::headset ? "headset" : "desktop"; }

namespace {

using detail::OverrideLocs;

// Reads the fields of one mapping. A value set by --set is reported at its --set, not at a line of the file.
class Fields {
 public:
  Fields(const YAML::Node& map, std::string file, const OverrideLocs& where, std::string prefix, Diagnostics& diag)
      : map_(map), file_(std::move(file)), where_(where), prefix_(std::move(prefix)), diag_(diag) {}

  bool has(const std::string& key) const { return map_[key].IsDefined() && !map_[key].IsNull(); }
  YAML::Node node(const std::string& key) const { return map_[key]; }

  SourceLoc loc(const std::string& key) const {
    if (auto it = where_.find(prefix_ + key); it != where_.end()) return it->second;
    return loc_of(has(key) ? map_[key] : map_, file_);
  }
  SourceLoc loc(const std::string& key, const YAML::Node& element) const {
    if (auto it = where_.find(prefix_ + key); it != where_.end()) return it->second;
    return loc_of(element, file_);
  }

  void error(const SourceLoc& loc, const std::string& message) { diag_.error(loc, message); }
  void missing(const std::string& key, const std::string& what) {
    error(loc_of(map_, file_), "missing field '" + prefix_ + key + "': " + what);
  }

  // The core converters locate errors by the node's mark; re-issue them at our location (a --set has none).
  template <class T>
  std::optional<T> at(const SourceLoc& loc, const std::function<std::optional<T>(Diagnostics&)>& convert) {
    Diagnostics scratch;
    std::optional<T> v = convert(scratch);
    for (const Diagnostic& d : scratch.all()) error(loc, d.message);
    return v;
  }

  std::optional<double> number(const std::string& key, const YAML::Node& n, const std::string& what) {
    return at<double>(loc(key, n), [&](Diagnostics& d) { return as_number(n, file_, what, d); });
  }

  // A length: positive, or non-negative with allow_zero. Missing: nullopt, reported only when `required` says why.
  std::optional<double> length(const std::string& key, const char* required = nullptr, bool allow_zero = false) {
    if (!has(key)) {
      if (required) missing(key, required);
      return std::nullopt;
    }
    std::optional<double> v = number(key, node(key), prefix_ + key);
    if (v && (allow_zero ? *v < 0 : *v <= 0)) {
      error(loc(key), prefix_ + key + (allow_zero ? " must not be negative" : " must be positive") + ", got " +
                          short_number(*v));
      return std::nullopt;
    }
    return v;
  }

  // A flow list of exactly `count` numbers, each checked by `element`.
  std::optional<std::vector<double>> numbers(const std::string& key, size_t count,
                                             const std::function<bool(double, const SourceLoc&)>& element) {
    const YAML::Node n = node(key);
    if (!n.IsSequence() || (count && n.size() != count)) {
      error(loc(key), prefix_ + key + " must be a list of " + (count ? std::to_string(count) + " " : "") +
                          "numbers, got " + (n.IsSequence() ? std::to_string(n.size()) + " entries" : yaml_kind(n)));
      return std::nullopt;
    }
    std::vector<double> out;
    bool ok = true;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string what = prefix_ + key + "[" + std::to_string(i) + "]";
      std::optional<double> v = number(key, n[i], what);
      ok = ok && v && element(*v, loc(key, n[i]));
      out.push_back(v.value_or(0));
    }
    return ok ? std::optional(out) : std::nullopt;
  }

  std::function<bool(double, const SourceLoc&)> positive(const std::string& key) {
    return [this, key](double v, const SourceLoc& l) {
      if (v > 0) return true;
      error(l, prefix_ + key + " entries must be positive, got " + short_number(v));
      return false;
    };
  }

 private:
  const YAML::Node map_;
  std::string file_;
  const OverrideLocs& where_;
  std::string prefix_;
  Diagnostics& diag_;
};

void read_resolution(Fields& f, DisplayProfile& p) {
  if (!f.has("resolution")) return f.missing("resolution", "[width, height] in pixels (the whole panel for a headset)");
  const auto whole = [&](double v, const SourceLoc& l) {
    if (v >= 1 && v <= 32768 && v == double(int64_t(v))) return true;
    f.error(l, "resolution entries must be whole numbers of pixels in 1..32768, got " + short_number(v));
    return false;
  };
  auto r = f.numbers("resolution", 2, whole);
  if (!r) return;
  p.width_px = uint32_t((*r)[0]);
  p.height_px = uint32_t((*r)[1]);
  if (p.kind == DisplayKind::headset && p.width_px % 2)
    f.error(f.loc("resolution"), "resolution width " + std::to_string(p.width_px) +
                                     " of a headset panel must be even: each eye sees half of it");
}

void read_desktop(Fields& f, DisplayProfile& p) {
  const bool diagonal = f.has("diagonal_in"), width = f.has("width_mm");
  if (diagonal && (width || f.has("height_mm"))) {
    f.error(f.loc("diagonal_in"), "give either diagonal_in or width_mm (and height_mm), not both");
  } else if (diagonal) {
    auto d = f.length("diagonal_in");
    if (d && p.width_px) {
      const ScreenSize s = screen_size_from_diagonal(*d, p.width_px, p.height_px);
      p.width_mm = s.width_mm;
      p.height_mm = s.height_mm;
    }
  } else if (width) {
    p.width_mm = f.length("width_mm").value_or(0);
    if (f.has("height_mm"))
      p.height_mm = f.length("height_mm").value_or(0);
    else if (p.width_px)
      p.height_mm = screen_height_from_width(p.width_mm, p.width_px, p.height_px);  // square pixels
  } else {
    f.missing("diagonal_in", "the screen size, as diagonal_in (inches) or width_mm (and height_mm)");
  }
  p.viewer_distance_mm = f.length("viewer_distance_mm", "the distance from the eye to the screen, mm").value_or(0);
}

void read_distortion(const YAML::Node& n, const std::string& file, const OverrideLocs& where, Fields& parent,
                     DistortionSpec& out, Diagnostics& diag) {
  if (!n.IsMap())
    return parent.error(parent.loc("distortion"),
                        "distortion must be a mapping {model, coefficients, aberration}, got " + yaml_kind(n));
  check_keys(n, detail::distortion_keys(), file, "'distortion'", diag);
  Fields f(n, file, where, "distortion.", diag);
  const std::vector<std::string> models{"polynomial", "panotools", "none"};
  if (!f.has("model")) return f.missing("model", "polynomial, panotools or none (docs/distortion.md)");
  auto model = f.at<std::string>(f.loc("model"), [&](Diagnostics& d) {
    return as_string(f.node("model"), file, "distortion.model", d);
  });
  if (!model) return;
  if (std::find(models.begin(), models.end(), *model) == models.end())
    return f.error(f.loc("model"), "unknown distortion model '" + *model + "'" + did_you_mean(*model, models) +
                                       "; models: polynomial, panotools, none");
  out.model = *model;
  // Panotools is g(r) = a·r³ + b·r² + c·r + d: exactly four; the polynomial takes k1, k2, ... (docs/distortion.md).
  const size_t count = *model == "panotools" ? 4 : 0;
  if (f.has("coefficients")) {
    auto any = [](double, const SourceLoc&) { return true; };
    if (auto c = f.numbers("coefficients", count, any)) {
      if (c->size() > kMaxDistortionCoefficients)
        f.error(f.loc("coefficients"), "distortion coefficients: the polynomial model takes at most " +
                                           std::to_string(kMaxDistortionCoefficients) + " (k1..k4), got " +
                                           std::to_string(c->size()));
      else
        out.coefficients = *c;
    }
  } else if (*model != "none") {
    f.missing("coefficients", *model == "panotools" ? "[a, b, c, d]" : "[k1, k2, ...]");
  }
  if (*model == "none" && !out.coefficients.empty())
    f.error(f.loc("coefficients"), "distortion model 'none' takes no coefficients");
  if (f.has("aberration"))
    if (auto a = f.numbers("aberration", 3, f.positive("aberration"))) out.aberration = {(*a)[0], (*a)[1], (*a)[2]};
}

void read_headset(Fields& f, DisplayProfile& p, const std::string& file, const OverrideLocs& where, Diagnostics& diag) {
  if (!f.has("panel_mm")) {
    f.missing("panel_mm", "[width, height] of the whole panel in mm");
  } else if (auto s = f.numbers("panel_mm", 2, f.positive("panel_mm"))) {
    p.width_mm = (*s)[0];
    p.height_mm = (*s)[1];
  }
  auto focal = f.length("focal_length_mm", "the lens focal length f, mm (docs/stereo.md)");
  auto gap = f.length("lens_to_panel_mm", "the lens-to-panel distance d', mm (less than the focal length)");
  auto relief = f.length("eye_relief_mm", "the eye-to-lens distance e_r, mm", true);
  p.focal_length_mm = focal.value_or(0);
  p.lens_to_panel_mm = gap.value_or(0);
  p.eye_relief_mm = relief.value_or(0);
  if (focal && gap && relief) try {
      thin_lens_magnifier(*focal, *gap, *relief);  // the one place that knows when a lens makes no virtual image
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics().all()) f.error(f.loc("lens_to_panel_mm"), d.message);
    }
  p.lens_separation_mm = f.has("lens_separation_mm") ? f.length("lens_separation_mm", nullptr, true).value_or(0)
                                                     : p.ipd_mm;  // lenses IPD apart unless stated (docs/stereo.md)
  p.lens_diameter_mm = f.length("lens_diameter_mm").value_or(0);
  if (f.has("distortion")) read_distortion(f.node("distortion"), file, where, f, p.distortion, diag);
}

// Both eyes must look at the screen (desktop) or through their half of the panel (headset).
void check_widths(Fields& f, const DisplayProfile& p) {
  if (p.width_mm <= 0) return;
  const std::string what = p.kind == DisplayKind::headset ? "panel" : "screen";
  auto wider = [&](const std::string& key, double v) {
    if (v > p.width_mm)
      f.error(f.loc(key), key + " (" + short_number(v) + (f.has(key) ? "" : ", the default") + ") is wider than the " +
                              what + " (" + short_number(p.width_mm) + " mm)");
  };
  wider("ipd_mm", p.ipd_mm);
  if (p.kind == DisplayKind::headset && f.has("lens_separation_mm")) wider("lens_separation_mm", p.lens_separation_mm);
}

}  // namespace

// Coefficients that fold the image are an error (docs/distortion.md): the warp must be monotonic over every
// radius the eye sees, d(r·g(r))/dr > 0 out to the farthest corner of its viewport.
void check_fold(Fields& f, const DisplayProfile& p) {
  if (p.kind != DisplayKind::headset || p.distortion.model == "none") return;
  try {
    const LensWarp w = lens_warp(p);
    const double r_max = max_eye_radius(p, w);
    if (const auto r = fold_radius(w, r_max))
      f.error(f.loc("distortion"), "distortion coefficients fold the image: d(r·g(r))/dr reaches 0 at r = " +
                                       short_number(*r) + " (the eye sees out to r = " + short_number(r_max) +
                                       "); the warp must be monotonic over the field");
  } catch (const InputError& e) {
    f.error(f.loc("distortion"), e.what());
  }
}

std::optional<DisplayProfile> parse_profile(const std::string& yaml_text, const std::string& file,
                                            const std::vector<ProfileOverride>& overrides, Diagnostics& diag) {
  const int errors_before = diag.error_count();
  YAML::Node root = parse_yaml(yaml_text, file, diag);
  if (diag.error_count() > errors_before) return std::nullopt;
  if (!root.IsMap()) {
    diag.error(loc_of(root, file), "a display profile must be a mapping (kind, resolution, ...), got " + yaml_kind(root));
    return std::nullopt;
  }
  OverrideLocs where;
  detail::apply_profile_overrides(root, overrides, where, diag);
  Fields f(root, file, where, "", diag);
  DisplayProfile p;
  p.path = file;
  if (!f.has("kind")) {
    f.missing("kind", "desktop or headset");
    check_keys(root, detail::profile_keys(std::nullopt), file, "a display profile", diag);
    return std::nullopt;
  }
  auto kind_text = f.at<std::string>(f.loc("kind"), [&](Diagnostics& d) { return as_string(f.node("kind"), file, "kind", d); });
  const std::optional<DisplayKind> kind = kind_text ? detail::parse_kind(*kind_text) : std::nullopt;
  if (kind_text && !kind)
    f.error(f.loc("kind"), "kind must be desktop or headset, got '" + *kind_text + "'" +
                               did_you_mean(*kind_text, {"desktop", "headset"}));
  check_keys(root, detail::profile_keys(kind), file,
             kind ? std::string("a ") + display_kind_name(*kind) + " profile" : "a display profile", diag);
  if (!kind) return std::nullopt;
  p.kind = *kind;
  if (f.has("description"))
    f.at<std::string>(f.loc("description"), [&](Diagnostics& d) { return as_string(f.node("description"), file, "description", d); });
  read_resolution(f, p);
  if (f.has("ipd_mm")) p.ipd_mm = f.length("ipd_mm", nullptr, true).value_or(p.ipd_mm);  // IPD 0 is allowed
  if (p.kind == DisplayKind::desktop)
    read_desktop(f, p);
  else
    read_headset(f, p, file, where, diag);
  check_widths(f, p);
  if (diag.error_count() > errors_before) return std::nullopt;
  check_fold(f, p);
  if (diag.error_count() > errors_before) return std::nullopt;
  return p;
}

}  // namespace vrg::optics
