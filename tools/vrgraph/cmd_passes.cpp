#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/text.hpp"
#include "graph/pass_schema.hpp"
#include "passes/builtin.hpp"

namespace vrg::tool {
namespace {

std::string formats(const std::vector<Format>& f) {
  std::vector<std::string> n;
  for (Format x : f) n.emplace_back(format_name(x));
  return join(n, "|");
}

nlohmann::json slot_json(const graph::SlotSpec& s) {
  return {{"name", s.name}, {"formats", formats(s.formats)}, {"use", graph::use_name(s.use)},
          {"optional", s.optional}, {"description", s.description}};
}

}  // namespace

int cmd_passes(bool json) {
  const auto& all = passes::builtin_registry().all();
  if (json) {
    nlohmann::json j = nlohmann::json::array();
    for (const graph::PassType& t : all) {
      const graph::PassSchema& s = t.schema;
      nlohmann::json jt{{"type", s.type}, {"summary", s.summary},
                        {"kind", s.kind == graph::PassKind::raster ? "raster" : "compute"}};
      jt["inputs"] = nlohmann::json::array();
      jt["outputs"] = nlohmann::json::array();
      jt["params"] = nlohmann::json::array();
      for (const auto& slot : s.inputs) jt["inputs"].push_back(slot_json(slot));
      for (const auto& slot : s.outputs) jt["outputs"].push_back(slot_json(slot));
      for (const auto& p : s.params)
        jt["params"].push_back({{"name", p.name}, {"type", graph::param_type_name(p.type)}, {"unit", p.unit},
                                {"range", graph::param_range_string(p)}, {"default", graph::param_default_string(p)},
                                {"description", p.description}});
      j.push_back(jt);
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  for (const graph::PassType& t : all) {
    const graph::PassSchema& s = t.schema;
    std::printf("%s: %s\n", s.type.c_str(), s.summary.c_str());
    for (const auto& slot : s.inputs)
      std::printf("  in  %-10s %-28s %s\n", slot.name.c_str(), formats(slot.formats).c_str(), slot.description.c_str());
    for (const auto& slot : s.outputs)
      std::printf("  out %-10s %-28s %s\n", slot.name.c_str(), formats(slot.formats).c_str(), slot.description.c_str());
    for (const auto& p : s.params)
      std::printf("  param %-10s %-8s %-4s range %-28s default %-14s %s\n", p.name.c_str(),
                  std::string(graph::param_type_name(p.type)).c_str(), p.unit.c_str(),
                  graph::param_range_string(p).c_str(), graph::param_default_string(p).c_str(), p.description.c_str());
    std::printf("\n");
  }
  return 0;
}

}  // namespace vrg::tool
