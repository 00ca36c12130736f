// Graph outputs written into images the caller owns (docs/live.md, "Imported images"). The producing pass writes
// the caller's image directly when it can; otherwise the compiler inserts a conversion pass (`NAME:present`, the
// registry's internal `present` type) that draws the graph's image into the caller's, and says why.
#include <algorithm>

#include "core/spelling.hpp"
#include "graph/compiler_internal.hpp"

namespace vrg::graph::detail {
namespace {

// The usage the graph's own steps need of a resource, in import usage bits.
unsigned usage_needed(const Plan& plan, int r) {
  unsigned needs = 0;
  for (const PlannedStep& step : plan.steps)
    for (const StepResourceUse& u : step.uses) {
      if (u.resource != r) continue;
      switch (u.use) {
        case Use::storage_read:
        case Use::storage_write:
        case Use::storage_read_write: needs |= import_storage; break;
        case Use::sampled_read: needs |= import_sampled; break;
        case Use::color_attachment: needs |= import_color_attachment; break;
        case Use::transfer_read: needs |= import_transfer_src; break;
        case Use::transfer_write: needs |= import_transfer_dst; break;
        default: needs |= import_transfer_src | import_transfer_dst; break;
      }
    }
  return needs;
}

std::string why_converted(const ImportDesc& d, const PlannedResource& r, unsigned needs) {
  if (d.rotating) return "a different image each frame (a pass writes its descriptors once)";
  if (d.format != r.format)
    return "the pass writes " + std::string(format_name(r.format)) + " and the image is " +
           std::string(format_name(d.format));
  if ((d.usage & needs) != needs) return "the image lacks " + import_usage_string(needs & ~d.usage) + " usage";
  return "";
}

void insert_conversion(Build& b, PlannedImport& imp, const PassType& present) {
  Plan& plan = b.plan;
  const int src = imp.resource;
  const int pass_index = int(plan.passes.size());
  // The pass keeps writing the graph's own image, renamed; the output's name is the caller's image from now on.
  PlannedResource& graph_image = plan.resources[size_t(src)];
  graph_image.name = imp.output + ":src";
  graph_image.kind = ResourceKind::transient;
  graph_image.consumers.push_back(pass_index);
  PlannedResource dst;
  dst.name = imp.output;
  dst.kind = ResourceKind::imported;
  dst.format = imp.desc.format;
  dst.size = graph_image.size;
  dst.size_source = "the caller's image (any size: the conversion scales)";
  dst.loc = graph_image.loc;
  dst.producer = pass_index;
  dst.bytes = dst.size.pixels() * uint64_t(format_bytes_per_pixel(dst.format));
  const SourceLoc loc = graph_image.loc;
  plan.resources.push_back(dst);  // graph_image dangles from here on: the vector may have moved
  imp.resource = int(plan.resources.size()) - 1;
  imp.converted_by = pass_index;

  PlannedPass pp;
  pp.name = imp.output + ":present";
  pp.type = present.schema.type;
  pp.pass_type = &present;
  pp.loc = loc;
  for (const ParamSpec& spec : present.schema.params)
    if (spec.default_value) pp.params.set(spec.name, *spec.default_value);
  pp.inputs["src"] = src;
  pp.outputs["dst"] = imp.resource;
  pp.inserted_because = imp.reason;
  pp.first_step = int(plan.steps.size());
  pp.step_count = 1;
  PlannedStep step;
  step.pass = pass_index;
  step.name = "main";
  step.raster = true;
  step.record = present.schema.record;
  for (const auto& [slot_spec, r] : {std::pair{present.schema.find_input("src"), src},
                                     std::pair{present.schema.find_output("dst"), imp.resource}}) {
    step.uses.push_back({r, slot_spec->use});
    plan.resources[size_t(r)].use_mask |= 1u << unsigned(slot_spec->use);
  }
  plan.steps.push_back(std::move(step));
  plan.passes.push_back(std::move(pp));
}

}  // namespace

void plan_imports(Build& b) {
  Plan& plan = b.plan;
  for (const auto& [name, desc] : b.options.imports) {
    const SourceLoc loc{"import of '" + name + "'", 0, 0};
    const int r = plan.find_resource(name);
    if (r < 0 || std::find(plan.outputs.begin(), plan.outputs.end(), name) == plan.outputs.end()) {
      b.diag.error(loc, "'" + name + "' is not an output of the graph" + did_you_mean(name, plan.outputs));
      continue;
    }
    const PlannedResource& res = plan.resources[size_t(r)];
    if (res.buffer || format_is_depth(res.format) || res.kind != ResourceKind::output) {
      b.diag.error(loc, "output '" + name + "' is " + (res.buffer ? "a buffer" : format_is_depth(res.format) ? "a depth image" : "a graph input") +
                            "; only a color image a pass writes can go into the caller's image");
      continue;
    }
    PlannedImport imp{name, r, desc, -1, why_converted(desc, res, usage_needed(plan, r))};
    if (imp.reason.empty()) {
      plan.resources[size_t(r)].kind = ResourceKind::imported;
    } else {
      const PassType* present = b.registry.find("present");
      if (!present || !present->schema.internal) {
        b.diag.error(loc, "output '" + name + "' needs a conversion (" + imp.reason +
                              ") and the pass registry has no internal 'present' pass type");
        continue;
      }
      insert_conversion(b, imp, *present);
      plan.notes.push_back("output '" + name + "' goes into the caller's " + std::string(format_name(desc.format)) +
                           " image through the inserted pass '" + name + ":present': " + imp.reason);
    }
    plan.imports.push_back(std::move(imp));
  }
}

}  // namespace vrg::graph::detail
