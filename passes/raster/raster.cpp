// `raster`: draws the scene (the lit Utah teapots) for one eye with the display profile's off-axis camera.
// Blinn-Phong with phong, gouraud or flat shading (REFERENCE.md section 8); reversed-Z by default. Outputs color
// (rgba16f), depth (d32) and, when connected, view_depth (r32f linear axial view depth in mm). Objects whose
// bounding sphere lies outside the eye's frustum are not drawn. Per-frame uniforms live in a uniform buffer
// (push constants stop at 128 B on lavapipe) and carry the deterministic spin of each object.
#include <cstring>
#include <map>
#include <memory>
#include <optional>

#include "gpu/graphics_pipeline.hpp"
#include "gpu/resources.hpp"
#include "graph/pass_kernel.hpp"
#include "passes/builtin.hpp"
#include "passes/common.hpp"
#include "passes/raster/camera.hpp"
#include "passes/raster/frame_uniforms.hpp"
#include "scene/mesh.hpp"
#include "scene/teapot.hpp"

namespace vrg::passes {
namespace {

using namespace graph;

void store(float* dst, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) dst[c * 4 + r] = float(m[c][r]);
}
void store(float* dst, const glm::dvec3& v, double w = 0.0) {
  dst[0] = float(v.x), dst[1] = float(v.y), dst[2] = float(v.z), dst[3] = float(w);
}

struct Draw {
  int object;
  uint32_t first_index, index_count;
  int32_t vertex_offset;
};

class RasterKernel final : public PassKernel {
 public:
  void prepare(const KernelContext& k) override {
    const ParamSet& p = k.pass.params;
    scene_ = *k.plan.scene;
    if (p.has("shading")) {
      const std::string& s = p.choice("shading");
      scene_.shading = s == "gouraud" ? scene::Shading::gouraud : s == "flat" ? scene::Shading::flat : scene::Shading::phong;
    }
    cam_ = eye_camera(scene_, *k.plan.display_profile, parse_eye(p.choice("eye")), parse_depth_mode(p.choice("depth")));
    size_ = k.resource("color").size;
    has_view_depth_ = k.connected("view_depth");
    build_geometry(k);
    uniforms_.emplace(k.gpu, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, k.name("frame uniforms"));

    gpu::GraphicsPipelineDesc d;
    d.vertex_shader = "raster_vert";
    d.fragment_shader = "raster_frag";
    d.vertex_stride = 2 * sizeof(glm::vec3);
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, sizeof(glm::vec3)}};
    d.color_formats = {VK_FORMAT_R16G16B16A16_SFLOAT};
    if (has_view_depth_) d.color_formats.push_back(VK_FORMAT_R32_SFLOAT);
    d.depth_format = VK_FORMAT_D32_SFLOAT;
    d.depth_compare = cam_.depth == optics::DepthMode::standard ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_GREATER;
    d.push_constant_bytes = sizeof(int32_t);
    d.spec = {{0, int32_t(scene_.shading)}};
    pipeline_.emplace(k.gpu, d, k.name("raster"));
    pipeline_->bind_uniform_buffer(0, *uniforms_);
  }

  void update(const KernelContext&, long long frame) override {
    auto* u = static_cast<FrameUniforms*>(uniforms_->mapped());
    std::memset(u, 0, sizeof *u);
    store(u->view, cam_.view);
    store(u->eye_world, cam_.eye_world, 1.0);
    store(u->ambient_light, scene_.ambient_light);
    u->counts[0] = int32_t(scene_.lights.size());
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

  void record(const KernelContext& k, VkCommandBuffer cmd, int) override {
    const bool reversed = cam_.depth != optics::DepthMode::standard;
    VkRenderingAttachmentInfo color[2]{};
    for (auto& c : color) {
      c.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
      c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      c.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      c.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    }
    color[0].imageView = k.image("color").view();
    color[0].clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    if (has_view_depth_) {
      color[1].imageView = k.image("view_depth").view();
      // Background: as far as the mapping goes (infinity for an infinite far plane).
      const float far = cam_.depth == optics::DepthMode::reversed_infinite ? std::numeric_limits<float>::infinity()
                                                                         : float(cam_.far_mm);
      color[1].clearValue.color = {{far, 0.0f, 0.0f, 0.0f}};
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = k.image("depth").view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {reversed ? 0.0f : 1.0f, 0};
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {size_.width, size_.height}};
    ri.layerCount = 1;
    ri.colorAttachmentCount = has_view_depth_ ? 2 : 1;
    ri.pColorAttachments = color;
    ri.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &ri);
    pipeline_->bind(cmd, size_.width, size_.height);
    const VkDeviceSize offset = 0;
    const VkBuffer vb = vertices_->handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, indices_->handle(), 0, VK_INDEX_TYPE_UINT32);
    for (const Draw& d : draws_) {
      const int32_t object = d.object;
      pipeline_->push(cmd, &object);
      vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, d.vertex_offset, 0);
    }
    vkCmdEndRendering(cmd);
  }

 private:
  // One mesh per tessellation level in use; each visible object draws the mesh of its level.
  void build_geometry(const KernelContext& k) {
    std::vector<glm::vec3> vertex_data;
    std::vector<uint32_t> index_data;
    std::map<int, Draw> meshes;
    const double focal_px = double(size_.height) * cam_.frustum.near / (cam_.frustum.top - cam_.frustum.bottom);
    const scene::Mesh probe = scene::tessellate_teapot(1);
    double model_radius = 0;
    for (const glm::vec3& v : probe.positions) model_radius = std::max(model_radius, double(glm::length(v)));
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      const scene::Object& o = scene_.objects[i];
      // The convex hull of the control points contains the patch, so the level-1 mesh radius (corner control
      // points) is exact only at the corners; pad it for the curved interior.
      const double radius = model_radius * o.scale * 1.1;
      if (!sphere_in_frustum(cam_, o.position, radius)) continue;
      const double distance = glm::length(glm::dvec3(cam_.view * glm::dvec4(o.position, 1.0)));
      const int level = scene_.tessellation_auto ? scene::auto_tessellation(radius, distance, focal_px)
                                                 : scene_.tessellation;
      if (!meshes.count(level)) {
        const scene::Mesh m = scene::tessellate_teapot(level);
        Draw d{0, uint32_t(index_data.size()), uint32_t(m.indices.size()), int32_t(vertex_data.size() / 2)};
        for (size_t v = 0; v < m.positions.size(); ++v) {
          vertex_data.push_back(m.positions[v]);
          vertex_data.push_back(m.normals[v]);
        }
        index_data.insert(index_data.end(), m.indices.begin(), m.indices.end());
        meshes[level] = d;
      }
      Draw d = meshes[level];
      d.object = int(i);
      draws_.push_back(d);
    }
    const size_t vbytes = std::max<size_t>(1, vertex_data.size() * sizeof(glm::vec3));
    const size_t ibytes = std::max<size_t>(4, index_data.size() * sizeof(uint32_t));
    vertices_.emplace(k.gpu, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, k.name("teapot vertices"));
    indices_.emplace(k.gpu, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, k.name("teapot indices"));
    if (!vertex_data.empty()) std::memcpy(vertices_->mapped(), vertex_data.data(), vertex_data.size() * sizeof(glm::vec3));
    if (!index_data.empty()) std::memcpy(indices_->mapped(), index_data.data(), index_data.size() * sizeof(uint32_t));
  }

  scene::Scene scene_;
  EyeCamera cam_{};
  Extent size_{};
  bool has_view_depth_ = false;
  std::vector<Draw> draws_;
  std::optional<gpu::Buffer> vertices_, indices_, uniforms_;
  std::optional<gpu::GraphicsPipeline> pipeline_;
};

}  // namespace

PassType raster_pass() {
  PassSchema s;
  s.type = "raster";
  s.summary = "Draws the scene for one eye with the display profile's off-axis camera (Blinn-Phong).";
  s.kind = PassKind::raster;
  s.outputs = {{"color", Use::color_attachment, {Format::rgba16f}, "linear radiance, rgba16f"},
               {"depth", Use::depth_attachment, {Format::d32}, "the depth buffer of the chosen mapping"},
               {"view_depth", Use::color_attachment, {Format::r32f}, "linear axial view depth in mm", true}};
  s.params = {
      {"eye", ParamType::choice, "", 0, 0, ParamValue{std::string("mono")}, "", "mono, left or right eye",
       {"mono", "left", "right"}},
      {"shading", ParamType::choice, "", 0, 0, std::nullopt, "the scene's", "phong, gouraud or flat",
       {"phong", "gouraud", "flat"}},
      {"size", ParamType::ivec2, "px", 1, 16384, std::nullopt, "the display's per-eye resolution",
       "render resolution; the eye's frustum is the same at any size"},
      {"depth", ParamType::choice, "", 0, 0, ParamValue{std::string("reversed")}, "",
       "depth mapping: reversed (default), standard, or reversed_infinite (far plane at infinity)",
       {"reversed", "standard", "reversed_infinite"}},
  };
  s.output_shape = [](const ShapeQuery& q, const std::string& slot) {
    const Format f = slot == "depth" ? Format::d32 : slot == "view_depth" ? Format::r32f : Format::rgba16f;
    // All attachments share one size: the `size` parameter, else the display's per-eye resolution.
    Extent size = q.display.value_or(Extent{1920, 1080});
    if (q.params.has("size")) size = {uint32_t(q.params.vec2("size")[0]), uint32_t(q.params.vec2("size")[1])};
    return OutputShape{f, true, size, true};
  };
  s.check = [](const ShapeQuery& q) {
    std::vector<std::string> errors;
    if (!q.has_scene) errors.push_back("a raster pass needs a 'scene:' section in the graph (for example preset: ee267)");
    return errors;
  };
  return {s, [] { return std::make_unique<RasterKernel>(); }};
}

}  // namespace vrg::passes
