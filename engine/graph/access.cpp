#include "graph/access.hpp"

#include <string>

namespace vrg::graph {

UseInfo use_info(Use u) {
  switch (u) {
    case Use::storage_read: return {Layout::general, stage_compute, access_storage_read, access_none};
    case Use::storage_write: return {Layout::general, stage_compute, access_none, access_storage_write};
    case Use::storage_read_write:
      return {Layout::general, stage_compute, access_storage_read, access_storage_write};
    case Use::sampled_read:
      return {Layout::shader_read_only, stage_compute | stage_fragment, access_sampled_read, access_none};
    case Use::color_attachment: return {Layout::color_attachment, stage_color_output, access_none, access_color_write};
    case Use::depth_attachment:
      return {Layout::depth_attachment, stage_depth_tests, access_depth_read, access_depth_write};
    case Use::transfer_write: return {Layout::transfer_dst, stage_copy, access_none, access_transfer_write};
    case Use::transfer_read: return {Layout::transfer_src, stage_copy, access_transfer_read, access_none};
    case Use::buffer_write: return {Layout::undefined, stage_compute, access_none, access_storage_write};
    case Use::buffer_read_write: return {Layout::undefined, stage_compute, access_storage_read, access_storage_write};
    case Use::indirect_read:
      return {Layout::undefined, stage_indirect | stage_compute, access_indirect_read | access_storage_read, access_none};
  }
  return {Layout::undefined, stage_none, access_none, access_none};
}

bool use_writes(Use u) { return use_info(u).writes != 0; }

bool use_is_buffer(Use u) { return u == Use::buffer_write || u == Use::buffer_read_write || u == Use::indirect_read; }

std::string_view use_name(Use u) {
  switch (u) {
    case Use::storage_read: return "storage-read";
    case Use::storage_write: return "storage-write";
    case Use::storage_read_write: return "storage-read-write";
    case Use::sampled_read: return "sampled-read";
    case Use::color_attachment: return "color-attachment";
    case Use::depth_attachment: return "depth-attachment";
    case Use::transfer_write: return "transfer-write";
    case Use::transfer_read: return "transfer-read";
    case Use::buffer_write: return "buffer-write";
    case Use::buffer_read_write: return "buffer-read-write";
    case Use::indirect_read: return "indirect-read";
  }
  return "?";
}

std::string_view layout_name(Layout l) {
  switch (l) {
    case Layout::undefined: return "UNDEFINED";
    case Layout::general: return "GENERAL";
    case Layout::shader_read_only: return "SHADER_READ_ONLY";
    case Layout::color_attachment: return "COLOR_ATTACHMENT";
    case Layout::depth_attachment: return "DEPTH_ATTACHMENT";
    case Layout::transfer_src: return "TRANSFER_SRC";
    case Layout::transfer_dst: return "TRANSFER_DST";
    case Layout::present_src: return "PRESENT_SRC";
  }
  return "?";
}

namespace {
template <size_t N>
std::string bits_string(unsigned bits, const std::pair<unsigned, const char*> (&names)[N]) {
  std::string out;
  for (const auto& [bit, name] : names)
    if (bits & bit) out += (out.empty() ? "" : "|") + std::string(name);
  return out.empty() ? "none" : out;
}
}  // namespace

std::string stages_string(unsigned stages) {
  static const std::pair<unsigned, const char*> names[] = {{stage_compute, "compute"},
                                                           {stage_fragment, "fragment"},
                                                           {stage_color_output, "color-output"},
                                                           {stage_depth_tests, "depth-tests"},
                                                           {stage_copy, "copy"},
                                                           {stage_indirect, "indirect"},
                                                           {stage_all, "all"}};
  return bits_string(stages, names);
}

std::string access_string(unsigned access) {
  static const std::pair<unsigned, const char*> names[] = {
      {access_storage_read, "storage-read"}, {access_storage_write, "storage-write"},
      {access_sampled_read, "sampled-read"}, {access_color_write, "color-write"},
      {access_depth_read, "depth-read"},     {access_depth_write, "depth-write"},
      {access_transfer_read, "transfer-read"}, {access_transfer_write, "transfer-write"},
      {access_indirect_read, "indirect-read"}, {access_memory, "memory"}};
  return bits_string(access, names);
}

}  // namespace vrg::graph
