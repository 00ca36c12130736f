#include "graph/compiler.hpp"

#include <map>

#include "core/spelling.hpp"
#include "graph/compiler_internal.hpp"

namespace vrg::graph {
namespace detail {
namespace {

std::vector<std::string> slot_names(const std::vector<SlotSpec>& slots) {
  std::vector<std::string> out;
  for (const SlotSpec& s : slots) out.push_back(s.name);
  return out;
}

std::vector<std::string> param_names(const PassSchema& s) {
  std::vector<std::string> out;
  for (const ParamSpec& p : s.params) out.push_back(p.name);
  return out;
}

void resolve_params(Build& b, const PassDesc& d, const PassSchema& schema, ParamSet& params) {
  for (const ParamEntry& e : d.params) {
    const ParamSpec* spec = schema.find_param(e.name);
    if (!spec) {
      b.diag.error(e.name_loc, "pass '" + d.name + "' (" + schema.type + ") has no parameter '" + e.name + "'" +
                                   did_you_mean(e.name, param_names(schema)));
      continue;
    }
    if (auto v = parse_param(*spec, e.value, e.value_loc, d.name, b.diag)) params.set(e.name, *v);
  }
  for (const ParamSpec& spec : schema.params)
    if (!params.has(spec.name) && spec.default_value) params.set(spec.name, *spec.default_value);
}

void resolve_slots(Build& b, const PassDesc& d, const PassSchema& schema, ResolvedPass& rp) {
  for (const SlotBinding& s : d.in) {
    if (!schema.find_input(s.slot)) {
      const bool is_output = schema.find_output(s.slot) != nullptr;
      b.diag.error(s.slot_loc, "pass '" + d.name + "' (" + schema.type + ") has no input slot '" + s.slot + "'" +
                                   (is_output ? " ('" + s.slot + "' is an output: put it under 'out')"
                                              : did_you_mean(s.slot, slot_names(schema.inputs))));
      continue;
    }
    rp.in[s.slot] = s.resource;
    rp.in_loc[s.slot] = s.resource_loc;
  }
  for (const SlotBinding& s : d.out) {
    if (!schema.find_output(s.slot)) {
      const bool is_input = schema.find_input(s.slot) != nullptr;
      b.diag.error(s.slot_loc, "pass '" + d.name + "' (" + schema.type + ") has no output slot '" + s.slot + "'" +
                                   (is_input ? " ('" + s.slot + "' is an input: put it under 'in')"
                                             : did_you_mean(s.slot, slot_names(schema.outputs))));
      continue;
    }
    rp.out[s.slot] = s.resource;
    rp.out_loc[s.slot] = s.resource_loc;
  }
  for (const SlotSpec& slot : schema.inputs)
    if (!slot.optional && !rp.in.count(slot.name))
      b.diag.error(d.loc, "pass '" + d.name + "' (" + schema.type + ") needs its input slot '" + slot.name +
                              "' connected (" + slot.description + ")");
  // A required output nobody named still has to exist (a raster pass needs its depth buffer): give it a
  // pass-private name, so it is planned like any other transient image.
  for (const SlotSpec& slot : schema.outputs)
    if (!slot.optional && !rp.out.count(slot.name)) {
      rp.out[slot.name] = d.name + "." + slot.name;
      rp.out_loc[slot.name] = d.loc;
    }
}

std::vector<std::string> known_resources(const Build& b) {
  std::vector<std::string> out;
  for (const auto& [name, _] : b.inputs) out.push_back(name);
  for (const auto& [name, _] : b.producer_of) out.push_back(name);
  for (const std::string& name : b.unresolved_outputs) out.push_back(name);
  return out;
}

}  // namespace

void resolve_passes(Build& b) {
  for (const InputDesc& in : b.graph.inputs) b.inputs[in.name] = &in;
  for (const PassDesc& d : b.graph.passes) {
    if (d.type.empty()) continue;  // the loader reported it
    const PassType* type = b.registry.find(d.type);
    if (type && type->schema.internal) type = nullptr;  // the compiler's own (imports.cpp), not for graph files
    if (!type) {
      for (const SlotBinding& o : d.out) b.unresolved_outputs.insert(o.resource);  // no cascade of "nobody writes"
      b.diag.error(d.type_loc, "unknown pass type '" + d.type + "'" + did_you_mean(d.type, b.registry.type_names()) +
                                   " (see 'vrgraph passes')");
      continue;
    }
    ResolvedPass rp;
    rp.desc = &d;
    rp.type = type;
    resolve_params(b, d, type->schema, rp.params);
    resolve_slots(b, d, type->schema, rp);
    b.passes.push_back(std::move(rp));
  }
  // Producers: one writer per resource, and never a graph input.
  for (int i = 0; i < int(b.passes.size()); ++i) {
    const ResolvedPass& p = b.passes[i];
    for (const auto& [slot, res] : p.out) {
      if (b.inputs.count(res)) {
        b.diag.error(p.out_loc.at(slot), "pass '" + p.desc->name + "' writes '" + res +
                                             "', which is a graph input (inputs are read-only; write a new resource)");
        continue;
      }
      auto [it, inserted] = b.producer_of.emplace(res, i);
      if (!inserted) {
        const ResolvedPass& first = b.passes[it->second];
        b.diag.error(p.out_loc.at(slot), "resource '" + res + "' has two producers: pass '" + first.desc->name +
                                             "' (line " + std::to_string(first.desc->loc.line) + ") and pass '" +
                                             p.desc->name + "'; each resource is written by one pass");
      }
    }
  }
  // Readers: every input slot names an existing resource.
  for (const ResolvedPass& p : b.passes)
    for (const auto& [slot, res] : p.in)
      if (!b.inputs.count(res) && !b.producer_of.count(res) && !b.unresolved_outputs.count(res))
        b.diag.error(p.in_loc.at(slot), "pass '" + p.desc->name + "' reads '" + res +
                                            "', which no pass writes and which is not a graph input" +
                                            did_you_mean(res, known_resources(b)));
  std::map<std::string, SourceLoc> listed;  // output -> where it is first listed
  for (const NamedRef& o : b.graph.outputs) {
    if (b.unresolved_outputs.count(o.name)) continue;
    if (!b.inputs.count(o.name) && !b.producer_of.count(o.name))
      b.diag.error(o.loc, "output '" + o.name + "' is not written by any pass" + did_you_mean(o.name, known_resources(b)));
    else if (auto [first, fresh] = listed.emplace(o.name, o.loc); !fresh)
      b.diag.error(o.loc, "output '" + o.name + "' is listed twice (first at line " + std::to_string(first->second.line) +
                              ", column " + std::to_string(first->second.col) + ")");
    else
      b.outputs.insert(o.name);
  }
  for (const ResourceDesc& r : b.graph.resources)
    if (b.unresolved_outputs.count(r.name)) continue;
    else if (!b.producer_of.count(r.name) && !b.inputs.count(r.name))
      b.diag.error(r.loc, "resource '" + r.name + "' is declared but no pass writes it" +
                              did_you_mean(r.name, known_resources(b)));
    else if (b.inputs.count(r.name))
      b.diag.error(r.loc, "resource '" + r.name + "' is a graph input; declare its format and size under 'inputs'");
}

}  // namespace detail

std::optional<Plan> compile_graph(const GraphDesc& graph, const PassRegistry& registry, const CompileOptions& options,
                                  Diagnostics& diag) {
  const int errors_before = diag.error_count();
  detail::Build b{graph, registry, options, diag};
  b.plan.graph_path = graph.path;
  b.plan.display = options.display;
  b.plan.display_profile = options.display_profile;
  b.plan.scene = options.scene;
  for (const NamedRef& o : graph.outputs) b.plan.outputs.push_back(o.name);
  detail::resolve_passes(b);
  if (!detail::check_cycles(b)) return std::nullopt;
  detail::cull_and_order(b);
  detail::shape_resources(b);
  if (diag.error_count() > errors_before) return std::nullopt;
  b.plan.readback_every_frame = options.readback_every_frame;
  detail::plan_imports(b);
  if (diag.error_count() > errors_before) return std::nullopt;
  detail::plan_memory(b.plan);
  detail::plan_barriers(b.plan);
  return std::move(b.plan);
}

}  // namespace vrg::graph
