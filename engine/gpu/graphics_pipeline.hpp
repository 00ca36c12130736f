// A graphics pipeline for dynamic rendering (Vulkan 1.3), with one descriptor set: the one way
// raster passes draw. Viewport and scissor are dynamic; the y flip is in the projection matrix (engine/optics).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/pipeline_layout.hpp"

namespace vrg::gpu {

class Context;
class Buffer;
class Image;

struct GraphicsPipelineDesc {
  // No fragment shader: a depth-only pipeline (a depth prepass), which writes no color attachment.
  std::string vertex_shader, fragment_shader;
  uint32_t vertex_stride = 0;
  std::vector<VkVertexInputAttributeDescription> attributes;  // binding 0
  std::vector<VkFormat> color_formats;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  VkCompareOp depth_compare = VK_COMPARE_OP_GREATER;
  bool depth_write = true;
  std::vector<VkDescriptorType> bindings{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER};  // set 0, bindings 0..n-1, both stages
  uint32_t push_constant_bytes = 0;
  std::vector<SpecConstant> spec;  // given to both stages
};

class GraphicsPipeline {
 public:
  GraphicsPipeline(Context& ctx, const GraphicsPipelineDesc& desc, std::string_view name);
  ~GraphicsPipeline();
  GraphicsPipeline(const GraphicsPipeline&) = delete;
  GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;

  void bind_uniform_buffer(uint32_t binding, const Buffer& buffer) { set_.write_uniform_buffer(binding, buffer); }
  void bind_uniform_ring(uint32_t binding, const UniformRing& ring) { set_.write_uniform_ring(binding, ring); }
  void bind_sampled_image(uint32_t binding, const Image& image, VkSampler sampler) {
    set_.write_sampled_image(binding, image, sampler);
  }
  // Binds the pipeline and its descriptor set (uniform rings at frame slot `slot`), and sets a viewport and
  // scissor over [0, width) x [0, height).
  void bind(VkCommandBuffer cmd, uint32_t width, uint32_t height, int slot = 0) const;
  // The same with the scissor over `area` only (a second pipeline inside a render begun over `area`).
  void bind(VkCommandBuffer cmd, VkRect2D area, uint32_t width, uint32_t height, int slot = 0) const;
  // Begins dynamic rendering over [0, width) x [0, height) into the attachments, then binds as bind() does.
  void begin(VkCommandBuffer cmd, uint32_t width, uint32_t height, uint32_t color_count,
             const VkRenderingAttachmentInfo* colors, const VkRenderingAttachmentInfo* depth, int slot = 0) const;
  // The same over `area` only (render area and scissor), the viewport staying [0, width) x [0, height): part of a
  // render, each pixel as the whole render has it.
  void begin(VkCommandBuffer cmd, VkRect2D area, uint32_t width, uint32_t height, uint32_t color_count,
             const VkRenderingAttachmentInfo* colors, const VkRenderingAttachmentInfo* depth, int slot = 0) const;
  // Binds an indexed mesh at vertex binding 0 (uint32 indices).
  static void bind_mesh(VkCommandBuffer cmd, const Buffer& vertices, const Buffer& indices);
  void push(VkCommandBuffer cmd, const void* data) const { set_.push(cmd, data); }

 private:
  Context& ctx_;
  DescriptorBinding set_;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace vrg::gpu
