#include "passes/raster/scene_renderer.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "gpu/context.hpp"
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

constexpr double kBackdropHalfSize = 2000;  // mm: the backdrop is 4 m across (scene/scene.hpp)

// Two triangles facing +z, counter-clockwise seen from the front.
scene::Mesh backdrop_mesh() {
  scene::Mesh m;
  const float h = float(kBackdropHalfSize);
  m.positions = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

}  // namespace

SceneRenderer::SceneRenderer(gpu::Context& ctx, const scene::Scene& scene, const EyeCamera& camera, Extent size,
                             bool view_depth, const std::string& name)
    : scene_(scene), cam_(camera), size_(size), view_depth_(view_depth) {
  build_geometry(ctx, name);
  uniforms_.emplace(ctx, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, name + ": frame uniforms");
  gpu::GraphicsPipelineDesc d;
  d.vertex_shader = "raster_vert";
  d.fragment_shader = "raster_frag";
  d.vertex_stride = 2 * sizeof(glm::vec3);
  d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)}};
  d.color_formats = {VK_FORMAT_R16G16B16A16_SFLOAT};
  if (view_depth_) d.color_formats.push_back(VK_FORMAT_R32_SFLOAT);
  d.depth_format = VK_FORMAT_D32_SFLOAT;
  d.depth_compare = cam_.depth == optics::DepthMode::standard ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_GREATER;
  d.push_constant_bytes = sizeof(int32_t);
  d.spec = {{0, int32_t(scene_.shading)}};
  pipeline_.emplace(ctx, d, name);
  pipeline_->bind_uniform_buffer(0, *uniforms_);
}

void SceneRenderer::update(long long frame) {
  auto* u = static_cast<FrameUniforms*>(uniforms_->mapped());
  std::memset(u, 0, sizeof *u);
  store(u->view, cam_.view);
  store(u->eye_world, cam_.eye_world, 1.0);
  store(u->ambient_light, scene_.ambient_light);
  u->counts[0] = int32_t(scene_.lights.size());
  u->counts[1] = int32_t(scene_.shading_cost);
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    const scene::PointLight& l = scene_.lights[i];
    store(u->light_position[i], l.position, 1.0);
    store(u->light_color[i], l.color);
    store(u->light_attenuation[i], glm::dvec3(l.kc, l.kl, l.kq));
  }
  const glm::dmat4 vp = cam_.projection * cam_.view;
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
}

void SceneRenderer::record(VkCommandBuffer cmd, const gpu::Image& color_image, const gpu::Image& depth_image,
                         const gpu::Image* view_depth_image) const {
  const bool reversed = cam_.depth != optics::DepthMode::standard;
  VkRenderingAttachmentInfo color[2]{};
  for (auto& c : color) {
    c.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    c.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  color[0].imageView = color_image.view();
  color[0].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
  if (view_depth_) {
    color[1].imageView = view_depth_image->view();
    // Background: as far as the mapping goes (infinity for an infinite far plane).
    const float far = cam_.depth == optics::DepthMode::reversed_infinite ? std::numeric_limits<float>::infinity()
                                                                       : float(cam_.far_mm);
    color[1].clearValue.color = {{far, 0.0f, 0.0f, 0.0f}};
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_image.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {reversed ? 0.0f : 1.0f, 0};
  pipeline_->begin(cmd, size_.width, size_.height, view_depth_ ? 2 : 1, color, &depth);
  gpu::GraphicsPipeline::bind_mesh(cmd, *vertices_, *indices_);
  for (const Draw& d : draws_) {
    const int32_t object = d.object;
    pipeline_->push(cmd, &object);
    vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, d.vertex_offset, 0);
  }
  vkCmdEndRendering(cmd);
}

void SceneRenderer::build_geometry(gpu::Context& ctx, const std::string& name) {
  std::vector<glm::vec3> vertex_data;
  std::vector<uint32_t> index_data;
  std::map<int, Draw> meshes;
  const double focal_px = double(size_.height) * cam_.frustum.near / (cam_.frustum.top - cam_.frustum.bottom);
  const scene::Mesh probe = scene::tessellate_teapot(1);
  double model_radius = 0;
  for (const glm::vec3& v : probe.positions) model_radius = std::max(model_radius, double(glm::length(v)));
  auto add_mesh = [&](int key, const scene::Mesh& m) {
    Draw d{0, uint32_t(index_data.size()), uint32_t(m.indices.size()), int32_t(vertex_data.size() / 2)};
    for (size_t v = 0; v < m.positions.size(); ++v) {
      vertex_data.push_back(m.positions[v]);
      vertex_data.push_back(m.normals[v]);
    }
    index_data.insert(index_data.end(), m.indices.begin(), m.indices.end());
    meshes[key] = d;
  };
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const scene::Object& o = scene_.objects[i];
    if (o.shape == scene::Shape::backdrop) {
      constexpr int kBackdropKey = -1;
      if (!sphere_in_frustum(cam_, o.position, kBackdropHalfSize * std::sqrt(2.0))) continue;
      if (!meshes.count(kBackdropKey)) add_mesh(kBackdropKey, backdrop_mesh());
      Draw d = meshes[kBackdropKey];
      d.object = int(i);
      draws_.push_back(d);
      continue;
    }
    // The convex hull of the control points contains the patch, so the level-1 mesh radius (corner control
    // points) is exact only at the corners; pad it for the curved interior.
    const double radius = model_radius * o.scale * 1.1;
    if (!sphere_in_frustum(cam_, o.position, radius)) continue;
    const double distance = glm::length(glm::dvec3(cam_.view * glm::dvec4(o.position, 1.0)));
    const int level = scene_.tessellation_auto ? scene::auto_tessellation(radius, distance, focal_px)
                                               : scene_.tessellation;
    if (!meshes.count(level)) add_mesh(level, scene::tessellate_teapot(level));
    Draw d = meshes[level];
    d.object = int(i);
    draws_.push_back(d);
  }
  const size_t vbytes = std::max<size_t>(1, vertex_data.size() * sizeof(glm::vec3));
  const size_t ibytes = std::max<size_t>(4, index_data.size() * sizeof(uint32_t));
  vertices_.emplace(ctx, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, name + ": teapot vertices");
  indices_.emplace(ctx, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, name + ": teapot indices");
  if (!vertex_data.empty()) std::memcpy(vertices_->mapped(), vertex_data.data(), vertex_data.size() * sizeof(glm::vec3));
  if (!index_data.empty()) std::memcpy(indices_->mapped(), index_data.data(), index_data.size() * sizeof(uint32_t));
}

}  // namespace vrg::passes
