// How a step of a pass touches an image or a buffer. The compiler plans every barrier and layout transition from these;
// pass code never writes a barrier (docs/design.md, engine rules). GPU-free: engine/gpu maps them to Vulkan.
#pragma once

#include <string_view>

namespace vrg::graph {

enum class Use : unsigned char {
  storage_read,      // imageLoad in a compute shader (GENERAL)
  storage_write,     // imageStore in a compute shader (GENERAL)
  storage_read_write,  // imageLoad and imageStore of the same image in one step (GENERAL)
  sampled_read,      // texelFetch / texture in a compute or fragment shader (SHADER_READ_ONLY)
  color_attachment,  // written by a raster pass (COLOR_ATTACHMENT)
  depth_attachment,  // written and tested by a raster pass (DEPTH_ATTACHMENT)
  transfer_write,    // upload of an input (TRANSFER_DST)
  transfer_read,     // readback of an output (TRANSFER_SRC)
  // Buffers (no layout): a storage buffer in a compute shader, and dispatch arguments.
  buffer_write,       // written by a compute shader
  buffer_read_write,  // read and written (atomics) by a compute shader
  indirect_read,      // vkCmdDispatchIndirect arguments, also read by the dispatched shader
};

// Whether a use is of a buffer rather than an image.
bool use_is_buffer(Use u);

enum class Layout : unsigned char {
  undefined, general, shader_read_only, color_attachment, depth_attachment, transfer_src, transfer_dst,
  present_src  // an imported swapchain image handed back for presentation
};

// Pipeline stages and accesses as bit sets (a reader set can span stages).
// stage_all and access_memory: whatever comes next, for images handed to the caller at the end of a frame.
enum StageBits : unsigned { stage_none = 0, stage_compute = 1, stage_fragment = 2, stage_color_output = 4,
                            stage_depth_tests = 8, stage_copy = 16, stage_indirect = 32, stage_all = 64 };
enum AccessBits : unsigned { access_none = 0, access_storage_read = 1, access_storage_write = 2, access_sampled_read = 4,
                             access_color_write = 8, access_depth_read = 16, access_depth_write = 32,
                             access_transfer_read = 64, access_transfer_write = 128, access_indirect_read = 256,
                             access_memory = 512 };

struct UseInfo {
  Layout layout;
  unsigned stages;
  unsigned reads;   // access bits
  unsigned writes;  // access bits; non-zero makes this use a write
};

UseInfo use_info(Use u);
bool use_writes(Use u);
std::string_view use_name(Use u);
std::string_view layout_name(Layout l);
std::string stages_string(unsigned stages);
std::string access_string(unsigned access);

}  // namespace vrg::graph
