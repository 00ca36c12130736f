#include "passes/raster/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "gpu/context.hpp"
#include "gpu/formats.hpp"
#include "passes/raster/frame_uniforms.hpp"
#include "scene/mesh.hpp"
#include "scene/teapot.hpp"

namespace vrg::passes {
namespace {

void store(float* dst, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) dst[c * 4 + r] = float(m[c][r]);
}
void store(float* dst, const glm::dvec3& v, double w = 0.0) {
  dst[0] = float(v.x), dst[1] = float(v.y), dst[2] = float(v.z), dst[3] = float(w);
}

// The teapot's bounding radius at scale 1: the level-1 mesh reaches the corner control points.
double teapot_radius() {
  static const double r = [] {
    double m = 0;
    for (const glm::vec3& v : scene::tessellate_teapot(1).positions) m = std::max(m, double(glm::length(v)));
    return m;
  }();
  return r;
}

// The part of a render that is drawn: the whole render for an empty area.
RenderArea drawn_area(const RenderArea& area, Extent size) {
  return area.empty() ? RenderArea{0, 0, size.width, size.height} : area;
}
// `hole` clipped to `area` (the bands around it and the depth clear must stay inside the render area).
RenderArea inside(const RenderArea& hole, const RenderArea& area) {
  if (hole.empty()) return {};
  const int32_t x0 = std::max(hole.x, area.x), y0 = std::max(hole.y, area.y);
  const int32_t x1 = std::min(hole.x + int32_t(hole.width), area.x + int32_t(area.width));
  const int32_t y1 = std::min(hole.y + int32_t(hole.height), area.y + int32_t(area.height));
  if (x1 <= x0 || y1 <= y0) return {};
  return {x0, y0, uint32_t(x1 - x0), uint32_t(y1 - y0)};
}

// Push constants of shaders/raster_shade.comp.
struct ShadePush {
  int32_t origin[2];
  int32_t size[2];
  float far_depth;
};

}  // namespace

DrawSelection select_draws(const scene::Scene& scene, const EyeCamera& cam, Extent size, const MeshLibrary* meshes) {
  DrawSelection out;
  const double focal_px = double(size.height) * cam.frustum.near / (cam.frustum.top - cam.frustum.bottom);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::Object& o = scene.objects[i];
    if (o.shape == scene::Shape::backdrop) {
      if (!sphere_in_frustum(cam, o.position, MeshLibrary::kBackdropHalfSize * std::sqrt(2.0))) continue;
      out.draws.push_back({int(i), meshes ? meshes->backdrop() : MeshLibrary::Range{}});
      continue;
    }
    // The convex hull of the control points contains the patch, so the level-1 mesh radius (corner control
    // points) is exact only at the corners; pad it for the curved interior.
    const double radius = teapot_radius() * o.scale * 1.1;
    if (!sphere_in_frustum(cam, o.position, radius)) continue;
    const double distance = glm::length(glm::dvec3(cam.view * glm::dvec4(o.position, 1.0)));
    const int level = scene.tessellation_auto ? scene::auto_tessellation(radius, distance, focal_px) : scene.tessellation;
    out.levels.push_back(level);
    out.draws.push_back({int(i), meshes ? meshes->teapot(meshes->level_at_least(level)) : MeshLibrary::Range{}});
  }
  return out;
}

std::shared_ptr<const MeshLibrary> scene_meshes(gpu::Context& ctx, const scene::Scene& scene,
                                                const std::vector<std::pair<EyeCamera, Extent>>& views,
                                                const std::string& name, const std::vector<int>& more_levels) {
  std::vector<int> levels{scene.tessellation};
  levels.insert(levels.end(), more_levels.begin(), more_levels.end());
  if (scene.tessellation_auto) {
    levels = moving_view_levels();
    // The levels of the views as given, so a still frame draws exactly what it asks for.
    for (const auto& [cam, size] : views)
      for (int l : select_draws(scene, cam, size, nullptr).levels) levels.push_back(l);
  }
  bool backdrop = false;
  for (const scene::Object& o : scene.objects) backdrop |= o.shape == scene::Shape::backdrop;
  return std::make_shared<const MeshLibrary>(ctx, levels, backdrop, name);
}

SceneRenderer::SceneRenderer(gpu::Context& ctx, const scene::Scene& scene, std::shared_ptr<const MeshLibrary> meshes,
                             optics::DepthMode depth, int slots, bool view_depth, ShadingPath path,
                             const std::string& name)
    : scene_(scene), meshes_(std::move(meshes)), depth_(depth), far_mm_(scene.camera.far_mm), view_depth_(view_depth),
      recorded_(slots) {
  uniforms_.emplace(ctx, sizeof(FrameUniforms), slots, name + ": frame uniforms");
  gpu::GraphicsPipelineDesc d;
  d.vertex_shader = "raster_vert";
  d.fragment_shader = "raster_frag";
  d.vertex_stride = 2 * sizeof(glm::vec3);
  d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)}};
  d.color_formats = {VK_FORMAT_R16G16B16A16_SFLOAT};
  if (view_depth_) d.color_formats.push_back(VK_FORMAT_R32_SFLOAT);
  d.depth_format = VK_FORMAT_D32_SFLOAT;
  d.depth_compare = depth_ == optics::DepthMode::standard ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_GREATER;
  d.bindings = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC};
  d.push_constant_bytes = sizeof(int32_t);
  d.spec = {{0, int32_t(scene_.shading)}};
  if (path == ShadingPath::deferred) {
    d.color_formats = {gpu::to_vk_format(kGBufferFormat), gpu::to_vk_format(kGBufferFormat)};
    d.spec.push_back({2, 1});  // DEFERRED
    const std::vector<VkDescriptorType> bindings{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                                 VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                                 VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
    const std::vector<gpu::SpecConstant> spec{{0, int32_t(scene_.shading)}, {3, view_depth_ ? 1 : 0}};
    shade_.emplace(ctx, "raster_shade", bindings, uint32_t(sizeof(ShadePush)), spec, name + ": deferred shading");
    shade_->bind_uniform_ring(0, *uniforms_);
    std::vector<gpu::SpecConstant> fill_spec = spec;
    fill_spec.push_back({4, 1});  // FILL
    fill_.emplace(ctx, "raster_shade", bindings, uint32_t(sizeof(ShadePush)), fill_spec, name + ": hole fill");
    fill_->bind_uniform_ring(0, *uniforms_);
  }
  if (path == ShadingPath::prepass) {
    gpu::GraphicsPipelineDesc p = d;
    p.fragment_shader.clear();
    p.spec.push_back({1, 1});  // DEPTH_ONLY
    prepass_.emplace(ctx, p, name + ": depth prepass");
    prepass_->bind_uniform_ring(0, *uniforms_);
    // The prepass left the nearest depth of every pixel: shade exactly the fragments that produced it.
    d.depth_compare = VK_COMPARE_OP_EQUAL;
    d.depth_write = false;
  }
  pipeline_.emplace(ctx, d, name);
  pipeline_->bind_uniform_ring(0, *uniforms_);
}

bool SceneRenderer::update(int slot, long long frame, const EyeCamera& cam, Extent size, const RenderArea& area,
                           const EyeCamera* cull, const RenderArea& hole) {
  auto* u = static_cast<FrameUniforms*>(uniforms_->slot(slot));
  std::memset(u, 0, sizeof *u);
  store(u->view, cam.view);
  store(u->eye_world, cam.eye_world, 1.0);
  store(u->ambient_light, scene_.ambient_light);
  u->counts[0] = int32_t(scene_.lights.size());
  u->counts[1] = int32_t(scene_.shading_cost);
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    const scene::PointLight& l = scene_.lights[i];
    store(u->light_position[i], l.position, 1.0);
    store(u->light_color[i], l.color);
    store(u->light_attenuation[i], glm::dvec3(l.kc, l.kl, l.kq));
  }
  const glm::dmat4 vp = cam.projection * cam.view;
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const scene::Object& o = scene_.objects[i];
    const glm::dmat4 model = scene::object_model(o, frame, scene_.frame_time_s);
    ObjectUniforms& ou = u->objects[i];
    store(ou.mvp, vp * model);
    store(ou.model, model);
    store(ou.normal_matrix, glm::dmat4(glm::transpose(glm::inverse(glm::dmat3(model)))));
    store(ou.ambient, o.material.ambient);
    store(ou.diffuse, o.material.diffuse);
    store(ou.specular, o.material.specular, o.material.shininess);
    store(ou.emission, o.material.emission);
  }
  std::vector<SceneDraw> draws = select_draws(scene_, cam, size, meshes_.get()).draws;
  if (cull) {
    const std::vector<SceneDraw> inside = select_draws(scene_, *cull, {area.width, area.height}, nullptr).draws;
    std::erase_if(draws, [&](const SceneDraw& d) {
      return std::none_of(inside.begin(), inside.end(), [&](const SceneDraw& i) { return i.object == d.object; });
    });
  }
  return recorded_.set(slot, {std::move(draws), size, area, inside(hole, drawn_area(area, size))});
}

void SceneRenderer::record(VkCommandBuffer cmd, int slot) const {
  const Recorded& r = recorded_[slot];
  const bool reversed = depth_ != optics::DepthMode::standard;
  VkRenderingAttachmentInfo color[2]{};
  for (auto& c : color) {
    c.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    c.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  color[0].imageView = color0_->view();
  color[0].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
  if (shade_) {
    color[0].clearValue.color = {{0.0f, 0.0f, 0.0f, -1.0f}};  // no object: the shading writes the background
    color[1].imageView = color1_->view();
    color[1].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;      // read only where an object was drawn
  } else if (view_depth_) {
    color[1].imageView = color1_->view();
    color[1].clearValue.color = {{background_view_depth(), 0.0f, 0.0f, 0.0f}};
  }
  const uint32_t attachments = shade_ || view_depth_ ? 2 : 1;
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_image_->view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {reversed ? 0.0f : 1.0f, 0};
  if (r.size.width == 0 || r.size.height == 0) return;  // an empty layer this frame: nothing to draw
  const RenderArea area = drawn_area(r.area, r.size);
  const VkRect2D rect{{area.x, area.y}, {area.width, area.height}};
  auto draw_all = [&](const gpu::GraphicsPipeline& p) {
    for (const SceneDraw& d : r.draws) {
      const int32_t object = d.object;
      p.push(cmd, &object);
      vkCmdDrawIndexed(cmd, d.mesh.index_count, 1, d.mesh.first_index, d.mesh.vertex_offset, 0);
    }
  };
  const gpu::GraphicsPipeline& first = prepass_ ? *prepass_ : *pipeline_;
  first.begin(cmd, rect, r.size.width, r.size.height, attachments, color, &depth, slot);
  if (!r.hole.empty()) {
    // A depth that no fragment passes (the test is strict), so the hole is neither drawn nor shaded. After a depth
    // prepass the shading's equal test would pass a fragment exactly on the near plane; that is harmless, since
    // no reader takes the hole.
    VkClearAttachment clear{VK_IMAGE_ASPECT_DEPTH_BIT};
    clear.clearValue.depthStencil = {reversed ? 1.0f : 0.0f, 0};
    const VkClearRect hole{{{r.hole.x, r.hole.y}, {r.hole.width, r.hole.height}}, 0, 1};
    vkCmdClearAttachments(cmd, 1, &clear, 1, &hole);
  }
  gpu::GraphicsPipeline::bind_mesh(cmd, meshes_->vertices(), meshes_->indices());
  draw_all(first);
  if (prepass_) {
    // Same render pass instance: the depth written above is what the equal test reads, with no barrier needed
    // (depth attachment accesses in rasterization order).
    pipeline_->bind(cmd, rect, r.size.width, r.size.height, slot);
    draw_all(*pipeline_);
  }
  vkCmdEndRendering(cmd);
}

}  // namespace vrg::passes

namespace vrg::passes {

// Where nothing is drawn the view depth is as far as the mapping goes (infinity for an infinite far plane).
float SceneRenderer::background_view_depth() const {
  return depth_ == optics::DepthMode::reversed_infinite ? std::numeric_limits<float>::infinity() : float(far_mm_);
}

void SceneRenderer::bind(const graph::KernelContext& k, const SceneTargets& t) {
  const gpu::Image* view_depth = view_depth_ ? &k.image(t.view_depth) : nullptr;
  depth_image_ = &k.image(t.depth);
  if (!shade_) {
    color0_ = &k.image(t.color), color1_ = view_depth;
    return;
  }
  color0_ = &k.image(t.position), color1_ = &k.image(t.normal);
  // Without a view depth output binding 4 is never written (VIEW_DEPTH off) but must hold an image.
  for (gpu::ComputeKernel* kernel : {&*shade_, &*fill_}) {
    kernel->bind_storage_image(1, *color0_);
    kernel->bind_storage_image(2, *color1_);
    kernel->bind_storage_image(3, k.image(t.color));
    kernel->bind_storage_image(4, view_depth ? *view_depth : k.image(t.color));
  }
}

std::vector<graph::StepSpec> scene_steps(const SceneTargets& t, bool deferred, const std::string& draw_name,
                                         const std::string& shade_name, graph::StepRecordFn draw,
                                         graph::StepRecordFn shade) {
  using graph::Use;
  graph::StepSpec d{draw_name, {{t.depth, Use::depth_attachment}}, true, std::move(draw)};
  if (!deferred) {
    d.uses.push_back({t.color, Use::color_attachment});
    if (!t.view_depth.empty()) d.uses.push_back({t.view_depth, Use::color_attachment});
    return {d};
  }
  d.uses.push_back({t.position, Use::color_attachment});
  d.uses.push_back({t.normal, Use::color_attachment});
  graph::StepSpec sh{shade_name,
                     {{t.position, Use::storage_read}, {t.normal, Use::storage_read}, {t.color, Use::storage_write}},
                     false, std::move(shade)};
  if (!t.view_depth.empty()) sh.uses.push_back({t.view_depth, Use::storage_write});
  return {d, sh};
}

std::vector<graph::ScratchSpec> gbuffer_scratch(const SceneTargets& t, bool deferred, Extent size) {
  if (!deferred) return {};
  return {{t.position, {kGBufferFormat, size}}, {t.normal, {kGBufferFormat, size}}};
}

void SceneRenderer::record_shading(VkCommandBuffer cmd, int slot) const {
  const Recorded& r = recorded_[slot];
  if (r.size.width == 0 || r.size.height == 0) return;
  const RenderArea area = drawn_area(r.area, r.size);
  auto dispatch = [&](const gpu::ComputeKernel& k, int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    if (x1 <= x0 || y1 <= y0) return;
    const ShadePush push{{x0, y0}, {x1 - x0, y1 - y0}, background_view_depth()};
    k.dispatch(cmd, uint32_t(x1 - x0 + 7) / 8, uint32_t(y1 - y0 + 7) / 8, &push, slot);
  };
  const int32_t ax1 = area.x + int32_t(area.width), ay1 = area.y + int32_t(area.height);
  if (r.hole.empty()) return dispatch(*shade_, area.x, area.y, ax1, ay1);
  // The area less its hole: the bands above and below it, then beside it; the hole itself is filled.
  const int32_t hx1 = r.hole.x + int32_t(r.hole.width), hy1 = r.hole.y + int32_t(r.hole.height);
  dispatch(*shade_, area.x, area.y, ax1, r.hole.y);
  dispatch(*shade_, area.x, hy1, ax1, ay1);
  dispatch(*shade_, area.x, r.hole.y, r.hole.x, hy1);
  dispatch(*shade_, hx1, r.hole.y, ax1, hy1);
  dispatch(*fill_, r.hole.x, r.hole.y, hx1, hy1);
}

}  // namespace vrg::passes
