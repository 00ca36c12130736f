// The foveation plan of a foveated_raster pass, from its parameters and the display profile: one function, used by
// the schema (to size the layer images at compile time) and by the kernel (to render them), so both agree.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/format.hpp"
#include "graph/frame_inputs.hpp"
#include "graph/params.hpp"
#include "graph/pass_schema.hpp"
#include "optics/foveation.hpp"
#include "optics/profile.hpp"

namespace vrg::passes {

optics::FoveationPlan foveated_layers(const graph::ParamSet& params, const optics::DisplayProfile& profile,
                                      Extent display);
// The geometry that plan was made for (its gaze: the `gaze` parameter or the image centre).
optics::FoveationGeometry foveated_geometry(const graph::ParamSet& params, const optics::DisplayProfile& profile,
                                            Extent display);
// The plan of one frame: the rest plan's squares moved to the frame's gaze for eye `eye` (0 left, 1 right), or
// the rest plan when the frame brings no gaze for it. The pass that renders the layers and every pass that reads
// them call this, so they agree on each frame's squares.
optics::FoveationPlan frame_layers(const optics::FoveationPlan& rest, const optics::FoveationGeometry& g,
                                   const graph::FrameInputs& inputs, int eye);
// The size layer i's image is allocated at: the display's for the fovea (fovea_full_size), what the layer can
// take at any gaze (optics::max_render_px) for the others, the outermost layer's own size.
Extent layer_allocation(const optics::FoveationGeometry& g, const optics::FoveationPlan& plan, size_t i);
// Whether layer i is the fovea drawn at one pixel per display pixel into a display-sized image (over its square
// only), so that it is bit for bit the full-resolution render.
bool fovea_full_size(const optics::FoveationPlan& plan, size_t i);

// The names of layer i's steps in a foveated_raster pass: its draw and, when it shades deferred, its shading (for
// tools that time each layer: foveabench).
std::string layer_draw_step(size_t i);
std::string layer_shading_step(size_t i);
// The name of the step that composites layer i into an output (`label`: "composite", or the view depth's).
std::string composite_step(size_t i, const std::string& label = "composite");
// The step that copies the fovea's interior into that output (composites_by_copy).
std::string composite_copy_step(const std::string& label = "composite");

// A register-blocked row of 8 pixels upsampled from a layer of `sampling_factor` (shaders/upsample_row.glsl) over
// squares extent_min to extent_max pixels wide: their texels per pixel, ceil(e/s)/e, lie between the bounds here
// (within 1/e above 1/s), which bound the texels each pixel may take, and so the window. The outermost layer's
// square is the whole image, so its bounds are one value; the default range is right for every square of 8 px or
// more, which is all the row readers take (narrower squares always blend, passes/foveated_raster/layer_tiles.cpp).
struct UpsampleRow {
  int window;                    // texels
  float texels_min, texels_max;  // per pixel
};
UpsampleRow upsample_row(double sampling_factor, int extent_min = 8, int extent_max = 16384);
// The bounds for layer i of `plan` over an image `width` px wide: one value for the outermost layer, whose square
// is always the image, and for an inner one the range of its squares from `inner_min` px wide to the image's width.
UpsampleRow layer_upsample_row(const optics::FoveationPlan& plan, size_t i, int width, int inner_min = 8);

// A composite dispatch covers up to this many rectangles of a layer's square at once (shaders/area_groups.glsl):
// lavapipe pays about 0.05 to 0.1 ms for each dispatch (docs/platform.md).
inline constexpr size_t kCompositeAreas = 4;

// The rectangles of one such dispatch, and where each one's workgroups start (passes::area_list).
struct AreaList {
  int32_t areas[kCompositeAreas][4];  // x0, y0, x1, y1; unused ones empty
  int32_t first[4];                   // the workgroups in all, then the first of rectangles 1 to 3
  int32_t columns[4];                 // each rectangle's workgroups per row
  bool operator==(const AreaList&) const = default;
};

// Push constants of shaders/foveate_composite.comp, shared by both foveation passes; the blocked upsample
// (shaders/foveate_upsample.comp) takes the same less blend_px.
struct CompositePush {
  AreaList parts;   // the parts of the square this dispatch covers
  int32_t rect[4];  // the layer's square in display pixels
  int32_t size[2];  // the layer's render size this frame (its image may be larger: allocated for any gaze)
  float blend_px;   // BLEND: the band's width
  bool operator==(const CompositePush&) const = default;
};
static_assert(sizeof(CompositePush) == 124);  // shaders/foveate_composite.comp's block: the ivec2s 8-aligned

// The plan a foveation pass would use for an image of `display` size, for its schema functions: nothing without a
// profile or when the parameters are invalid (plan_errors says why, for the schema's check).
std::optional<optics::FoveationPlan> plan_if_valid(const graph::ShapeQuery& q, Extent display);
std::vector<std::string> plan_errors(const graph::ShapeQuery& q, Extent display, const std::string& pass_type);

// Composite steps, outermost layer first (written over the whole image), then each inner layer blended over it.
// `image(i)` names the image layer i is read from.
// `record(c)` gives composite step c's record function. The outermost layer's step has a floor for `vrgraph bench`
// (StepSpec::floor_bytes): it writes every pixel of `target` and reads each of its layer's texels once. The inner
// layers' squares move with the gaze, so they have none.
// With `copy`, the fovea's interior (what it writes without blending) is a transfer copy of its own, a step after
// the fovea's composite step (composites_by_copy).
void add_composite_steps(std::vector<graph::StepSpec>& steps, size_t layers,
                         const std::function<std::string(size_t)>& image,
                         const std::function<graph::StepRecordFn(size_t)>& record, const std::string& target = "dst",
                         const std::string& label = "composite", const graph::StepRecordFn& copy = {});
// Whether the composite copies the fovea's interior by vkCmdCopyImage: a full-size fovea (read one texel per pixel)
// of the target's own format. On lavapipe a transfer copy costs about a fifth of a compute copy (docs/platform.md).
bool composites_by_copy(bool fovea_full_size, Format fovea, Format target);

// Parameter entries shared by the foveation passes: m, w0, gaze, layers, s2..s4, scheme.
std::vector<graph::ParamSpec> foveation_params();
// The composite's parameters, shared by foveated_raster and foveate: blend_px, and how it upsamples (upsample).
std::vector<graph::ParamSpec> composite_params();

}  // namespace vrg::passes
