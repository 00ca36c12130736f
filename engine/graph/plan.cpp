#include "graph/plan.hpp"

#include "core/text.hpp"

namespace vrg::graph {

std::string_view resource_kind_name(ResourceKind k) {
  switch (k) {
    case ResourceKind::input: return "input";
    case ResourceKind::transient: return "transient";
    case ResourceKind::output: return "output";
    case ResourceKind::scratch: return "scratch";
    case ResourceKind::history: return "history";
    case ResourceKind::imported: return "imported";
  }
  return "?";
}

std::string import_usage_string(unsigned usage) {
  std::vector<std::string> names;
  if (usage & import_storage) names.push_back("storage");
  if (usage & import_color_attachment) names.push_back("color-attachment");
  if (usage & import_sampled) names.push_back("sampled");
  if (usage & import_transfer_src) names.push_back("transfer-src");
  if (usage & import_transfer_dst) names.push_back("transfer-dst");
  return names.empty() ? "none" : join(names, "|");
}

std::string barrier_string(const Barrier& b, const std::vector<PlannedResource>& resources) {
  const std::string layouts = resources[b.resource].buffer ? std::string("buffer")
                                                           : std::string(layout_name(b.old_layout)) + " -> " +
                                                                 std::string(layout_name(b.new_layout));
  std::string s = "'" + resources[b.resource].name + "' " + layouts + ", " + stages_string(b.src_stages) + " (" +
                  access_string(b.src_access) + ") -> " + stages_string(b.dst_stages) + " (" +
                  access_string(b.dst_access) + ")";
  return s;
}

int Plan::find_resource(const std::string& name) const {
  for (int i = 0; i < int(resources.size()); ++i)
    if (resources[i].name == name) return i;
  return -1;
}

int Plan::find_pass(const std::string& name) const {
  for (int i = 0; i < int(passes.size()); ++i)
    if (passes[i].name == name) return i;
  return -1;
}

}  // namespace vrg::graph
