#include "graph/report.hpp"

#include <algorithm>

#include "core/text.hpp"
#include "graph/pass_schema.hpp"

namespace vrg::graph {
namespace {

std::string loc_string(const SourceLoc& l) {
  return l.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.col);
}

std::string pad(std::string s, size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

std::string bindings_string(const Plan& plan, const std::map<std::string, int>& m) {
  std::vector<std::string> parts;
  for (const auto& [slot, r] : m) parts.push_back(slot + "=" + plan.resources[r].name);
  return join(parts, " ");
}

std::string step_label(const Plan& plan, const PlannedStep& s) {
  const PlannedPass& p = plan.passes[s.pass];
  return p.step_count > 1 ? p.name + "/" + s.name : p.name;
}

nlohmann::json barrier_json(const Barrier& b, const Plan& plan) {
  return {{"resource", plan.resources[b.resource].name},
          {"old_layout", layout_name(b.old_layout)},
          {"new_layout", layout_name(b.new_layout)},
          {"src_stages", stages_string(b.src_stages)},
          {"src_access", access_string(b.src_access)},
          {"dst_stages", stages_string(b.dst_stages)},
          {"dst_access", access_string(b.dst_access)}};
}

}  // namespace

std::string plan_text(const Plan& plan) {
  const size_t n = plan.passes.size();
  std::string out = "graph " + plan.graph_path + ": " + std::to_string(n) + (n == 1 ? " pass runs, " : " passes run, ") +
                    std::to_string(plan.culled.size()) + " culled, " + std::to_string(plan.resources.size()) +
                    " images\n";
  for (const std::string& n : plan.notes) out += "note: " + n + "\n";
  out += "\nexecution order:\n";
  size_t name_w = 14, type_w = 12;  // columns widen for long names, keeping a space after each
  for (const PlannedPass& p : plan.passes) name_w = std::max(name_w, p.name.size() + 1), type_w = std::max(type_w, p.type.size() + 1);
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const PlannedPass& p = plan.passes[i];
    out += "  " + pad(std::to_string(i + 1) + ".", 4) + pad(p.name, name_w) + pad(p.type, type_w);
    if (!p.inputs.empty()) out += "in: " + bindings_string(plan, p.inputs) + "  ";
    out += "out: " + bindings_string(plan, p.outputs);
    if (p.step_count > 1) {
      std::vector<std::string> steps;
      for (int s = 0; s < p.step_count; ++s) steps.push_back(plan.steps[p.first_step + s].name);
      out += "  steps: " + join(steps, ", ");
    }
    if (!p.inserted_because.empty()) out += "  (inserted: " + p.inserted_because + ")";
    out += "\n";
  }
  if (!plan.imports.empty()) {
    out += "\nimported outputs (the caller's images):\n";
    for (const PlannedImport& imp : plan.imports)
      out += "  " + imp.output + ": " + std::string(format_name(imp.desc.format)) + ", " +
             import_usage_string(imp.desc.usage) + (imp.desc.rotating ? ", a new image each frame" : "") + ", arrives " +
             std::string(layout_name(imp.desc.arrive)) + ", leaves " + std::string(layout_name(imp.desc.leave)) + "; " +
             (imp.converted_by < 0 ? "written directly by pass '" + plan.passes[size_t(plan.resources[size_t(imp.resource)].producer)].name + "'"
                                   : "written by the inserted pass '" + plan.passes[size_t(imp.converted_by)].name + "'") +
             "\n";
  }
  out += "\nculled:\n";
  if (plan.culled.empty()) out += "  (none)\n";
  for (const CulledPass& c : plan.culled) out += "  " + c.name + " (" + c.type + ", " + loc_string(c.loc) + "): " + c.reason + "\n";
  const auto size_text = [](const PlannedResource& r) {
    return r.buffer ? std::to_string(r.bytes) + " B" : extent_string(r.size);
  };
  size_t res_w = 18, size_w = 11, format_w = 9;  // as above: long names, sizes and formats keep their columns apart
  for (const PlannedResource& r : plan.resources)
    res_w = std::max(res_w, r.name.size() + 2), size_w = std::max(size_w, size_text(r).size() + 2),
    format_w = std::max(format_w, format_name(r.format).size() + 1);
  out += "\nresources:\n  " + pad("name", res_w) + pad("kind", 11) + pad("format", format_w) + pad("size", size_w) +
         pad("steps", 8) + pad("memory", 22) + "size from\n";
  for (const PlannedResource& r : plan.resources) {
    const std::string steps = r.layered()        ? "layers"
                              : r.first_step < 0 ? "unused"
                                                 : std::to_string(r.first_step) + "-" + std::to_string(r.last_step);
    // An image no step uses is never made: one read as layers, or a transient nothing touches.
    const std::string mem = r.block >= 0 ? "block " + std::to_string(r.block) + " (" + human_bytes(r.bytes) + ")"
                            : r.kind == ResourceKind::imported    ? std::string("the caller's")
                            : r.first_step < 0 && !r.external() ? std::string("none")
                                                                : "own (" + human_bytes(r.bytes) + ")";
    out += "  " + pad(r.name, res_w) + pad(std::string(resource_kind_name(r.kind)), 11) +
           pad(r.buffer ? "buffer" : std::string(format_name(r.format)), format_w) + pad(size_text(r), size_w) +
           pad(steps, 8) + pad(mem, 22) + r.size_source + "\n";
  }
  out += "\nmemory blocks (transient images with disjoint lifetimes share one):\n";
  if (plan.blocks.empty()) out += "  (none)\n";
  for (size_t k = 0; k < plan.blocks.size(); ++k) {
    std::vector<std::string> names;
    for (int r : plan.blocks[k].resources) names.push_back(plan.resources[r].name);
    out += "  block " + std::to_string(k) + ": " + human_bytes(plan.blocks[k].bytes) + ": " + join(names, ", ") + "\n";
  }
  out += "peak transient memory: " + human_bytes(plan.transient_bytes_aliased) + " with aliasing, " +
         human_bytes(plan.transient_bytes_unaliased) + " without\n";
  out += "\nbarriers:\n";
  for (const Barrier& b : plan.setup_barriers) out += "  after upload: " + barrier_string(b, plan.resources) + "\n";
  for (const PlannedStep& s : plan.steps)
    for (const Barrier& b : s.barriers)
      out += "  before " + step_label(plan, s) + ": " + barrier_string(b, plan.resources) + "\n";
  for (const Barrier& b : plan.frame_readback_barriers)
    out += "  end of each frame, before its readback: " + barrier_string(b, plan.resources) + "\n";
  for (const Barrier& b : plan.frame_end_barriers)
    out += "  end of each frame, to the caller: " + barrier_string(b, plan.resources) + "\n";
  for (const Barrier& b : plan.readback_barriers) out += "  before readback: " + barrier_string(b, plan.resources) + "\n";
  return out;
}

nlohmann::json plan_json(const Plan& plan) {
  nlohmann::json j;
  j["graph"] = plan.graph_path;
  j["notes"] = plan.notes;
  j["outputs"] = plan.outputs;
  if (plan.display) j["display"] = {plan.display->width, plan.display->height};
  nlohmann::json passes = nlohmann::json::array();
  for (const PlannedPass& p : plan.passes) {
    nlohmann::json jp{{"name", p.name}, {"type", p.type}, {"line", p.loc.line}};
    if (!p.inserted_because.empty()) jp["inserted_because"] = p.inserted_because;
    for (const auto& [slot, r] : p.inputs) jp["in"][slot] = plan.resources[r].name;
    for (const auto& [slot, r] : p.outputs) jp["out"][slot] = plan.resources[r].name;
    for (const auto& [name, v] : p.params.values()) jp["params"][name] = param_value_string(v);
    nlohmann::json steps = nlohmann::json::array();
    for (int s = 0; s < p.step_count; ++s) {
      const PlannedStep& st = plan.steps[p.first_step + s];
      nlohmann::json js{{"name", st.name}, {"index", p.first_step + s}};
      js["barriers"] = nlohmann::json::array();
      for (const Barrier& b : st.barriers) js["barriers"].push_back(barrier_json(b, plan));
      steps.push_back(js);
    }
    jp["steps"] = steps;
    passes.push_back(jp);
  }
  j["schedule"] = passes;
  j["culled"] = nlohmann::json::array();
  for (const CulledPass& c : plan.culled)
    j["culled"].push_back({{"name", c.name}, {"type", c.type}, {"line", c.loc.line}, {"reason", c.reason}});
  j["resources"] = nlohmann::json::array();
  for (const PlannedResource& r : plan.resources) {
    nlohmann::json jr{{"name", r.name},
                      {"kind", resource_kind_name(r.kind)},
                      {"format", r.buffer ? std::string("buffer") : std::string(format_name(r.format))},
                      {"size", {r.size.width, r.size.height}},
                      {"size_from", r.size_source},
                      {"bytes", r.bytes},
                      {"first_step", r.first_step},
                      {"last_step", r.last_step}};
    jr["block"] = r.block >= 0 ? nlohmann::json(r.block) : nlohmann::json(nullptr);
    if (r.layered()) {
      jr["read_as_layers"] = nlohmann::json::array();
      for (int l : r.layers) jr["read_as_layers"].push_back(plan.resources[size_t(l)].name);
    }
    j["resources"].push_back(jr);
  }
  j["memory"]["blocks"] = nlohmann::json::array();
  for (const MemoryBlock& b : plan.blocks) {
    nlohmann::json names = nlohmann::json::array();
    for (int r : b.resources) names.push_back(plan.resources[r].name);
    j["memory"]["blocks"].push_back({{"bytes", b.bytes}, {"resources", names}});
  }
  j["memory"]["peak_transient_bytes_aliased"] = plan.transient_bytes_aliased;
  j["memory"]["peak_transient_bytes_unaliased"] = plan.transient_bytes_unaliased;
  j["setup_barriers"] = nlohmann::json::array();
  for (const Barrier& b : plan.setup_barriers) j["setup_barriers"].push_back(barrier_json(b, plan));
  j["readback_barriers"] = nlohmann::json::array();
  for (const Barrier& b : plan.readback_barriers) j["readback_barriers"].push_back(barrier_json(b, plan));
  j["frame_end_barriers"] = nlohmann::json::array();
  for (const Barrier& b : plan.frame_end_barriers) j["frame_end_barriers"].push_back(barrier_json(b, plan));
  j["imports"] = nlohmann::json::array();
  for (const PlannedImport& imp : plan.imports)
    j["imports"].push_back({{"output", imp.output},
                            {"format", format_name(imp.desc.format)},
                            {"usage", import_usage_string(imp.desc.usage)},
                            {"rotating", imp.desc.rotating},
                            {"arrive", layout_name(imp.desc.arrive)},
                            {"leave", layout_name(imp.desc.leave)},
                            {"converted_by", imp.converted_by < 0 ? nlohmann::json(nullptr)
                                                                  : nlohmann::json(plan.passes[size_t(imp.converted_by)].name)},
                            {"reason", imp.reason}});
  return j;
}

}  // namespace vrg::graph
