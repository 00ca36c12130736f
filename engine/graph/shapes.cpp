// Formats and sizes in execution order, scratch images and steps (docs/design.md: formats and sizes are inferred where
// not declared; a declared one that contradicts the pass is a mismatch error).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/text.hpp"
#include "graph/compiler_internal.hpp"
#include "graph/limits.hpp"
#include "graph/loader.hpp"
#include "graph/pass_schema.hpp"

namespace vrg::graph::detail {
namespace {

std::string formats_string(const std::vector<Format>& formats) {
  std::vector<std::string> names;
  for (Format f : formats) names.emplace_back(format_name(f));
  return join(names, "|");
}

bool accepts(const SlotSpec& slot, Format f) {
  for (Format a : slot.formats)
    if (a == f) return true;
  return false;
}

const ResourceDesc* declared(const Build& b, const std::string& name) {
  for (const ResourceDesc& r : b.graph.resources)
    if (r.name == name) return &r;
  return nullptr;
}

// Every image and buffer enters the plan here, so this is where names are kept unique across resources, scratch
// images and histories (two of one name would silently share, or split, one image), and where every image size is
// checked against the limit, whether it was declared, derived from the display profile or chosen by a pass.
int add_resource(Build& b, PlannedResource r) {
  if (const int other = b.plan.find_resource(r.name); other >= 0) {
    const PlannedResource& o = b.plan.resources[size_t(other)];
    b.diag.error(r.loc, "the name '" + r.name + "' is used twice: by the " + std::string(resource_kind_name(o.kind)) +
                            " image at line " + std::to_string(o.loc.line) + " (" + o.size_source + ") and by the " +
                            std::string(resource_kind_name(r.kind)) + " image here (" + r.size_source + ")");
  }
  if (!r.buffer) {
    r.bytes = r.size.pixels() * uint64_t(format_bytes_per_pixel(r.format));
    if (r.size.width < 1 || r.size.height < 1 || r.size.width > kMaxImageDimension ||
        r.size.height > kMaxImageDimension)
      b.diag.error(r.loc, "'" + r.name + "' would be " + extent_string(r.size) + " (" + r.size_source +
                              "); each side of an image must be 1.." + std::to_string(kMaxImageDimension) + " px");
  }
  b.plan.resources.push_back(std::move(r));
  return int(b.plan.resources.size()) - 1;
}

// Resolves a declared size; `like` may name any resource shaped so far.
std::optional<Extent> resolve_size(Build& b, const SizeExpr& s, const std::string& owner) {
  switch (s.kind) {
    case SizeExpr::Kind::fixed: return s.fixed;
    case SizeExpr::Kind::display:
      if (b.options.display) return *b.options.display;
      if (b.options.display_failed) return std::nullopt;  // its profile's failure is reported
      b.diag.error(s.loc, "size 'display' of '" + owner + "' needs a display profile: add 'display: NAME' to the graph");
      return std::nullopt;
    case SizeExpr::Kind::like: {
      const int r = b.plan.find_resource(s.like);
      if (r < 0) {
        b.diag.error(s.loc, "size of '" + owner + "' is 'like: " + s.like + "', but '" + s.like +
                                "' is not a resource shaped before it (an input, or written by an earlier pass)");
        return std::nullopt;
      }
      const Extent base = b.plan.resources[r].size;
      const double w = std::max(1.0, std::round(base.width * s.scale_x));
      const double h = std::max(1.0, std::round(base.height * s.scale_y));
      if (w > kMaxImageDimension || h > kMaxImageDimension) {
        b.diag.error(s.loc, "size of '" + owner + "' is " + short_number(w) + "x" + short_number(h) + ", above the " +
                                std::to_string(kMaxImageDimension) + " px limit");
        return std::nullopt;
      }
      return Extent{uint32_t(w), uint32_t(h)};
    }
  }
  return std::nullopt;
}

void add_inputs(Build& b) {
  for (const InputDesc& in : b.graph.inputs) {
    PlannedResource r;
    r.name = in.name;
    r.kind = ResourceKind::input;
    r.loc = in.loc;
    r.format = in.format ? *in.format : (in.channels == InputChannels::z ? Format::r32f : Format::rgba16f);
    if (auto it = b.options.input_sizes.find(in.name); it != b.options.input_sizes.end()) {
      r.size = it->second;
      r.size_source = "from the bound file";
      if (in.size && !(*in.size == r.size))
        b.diag.error(in.loc, "input '" + in.name + "' is declared " + extent_string(*in.size) +
                                 " but the bound file is " + extent_string(r.size));
    } else if (in.size) {
      r.size = *in.size;
      r.size_source = "declared " + extent_string(r.size);
    } else {
      r.size = b.options.assumed_input_size;
      r.size_source = "assumed (bind a file with --input for its real size)";
      b.plan.notes.push_back("input '" + in.name + "' has no file bound; its size is assumed to be " +
                             extent_string(r.size));
    }
    add_resource(b, r);
  }
}

// Checks what a consumer slot requires of a connected resource.
bool check_inputs(Build& b, const ResolvedPass& p, std::map<std::string, ImageShape>& shapes) {
  bool complete = true;
  for (const auto& [slot, res] : p.in) {
    const int r = b.plan.find_resource(res);
    if (r < 0) {
      complete = false;  // already reported (unknown resource or culled producer)
      continue;
    }
    const SlotSpec& spec = *p.type->schema.find_input(slot);
    const PlannedResource& pr = b.plan.resources[r];
    if (!accepts(spec, pr.format))
      b.diag.error(p.in_loc.at(slot), "format mismatch: slot '" + slot + "' of pass '" + p.desc->name + "' accepts " +
                                          formats_string(spec.formats) + ", but '" + res + "' is " +
                                          std::string(format_name(pr.format)));
    shapes[slot] = {pr.format, pr.size, pr.layered()};
  }
  return complete;
}

void shape_outputs(Build& b, const ResolvedPass& p, const ShapeQuery& q, int pass_index, PlannedPass& pp) {
  for (const auto& [slot, res] : p.out) {
    const SlotSpec& spec = *p.type->schema.find_output(slot);
    OutputShape os = p.type->schema.output_shape(q, slot);
    PlannedResource r;
    r.name = res;
    r.kind = b.outputs.count(res) ? ResourceKind::output : ResourceKind::transient;
    r.loc = p.out_loc.at(slot);
    r.producer = pass_index;
    r.format = os.format;
    r.size = os.size;
    r.size_source = "from pass '" + p.desc->name + "'";
    if (const ResourceDesc* d = declared(b, res)) {
      if (d->format) {
        if (os.format_fixed && *d->format != os.format)
          b.diag.error(d->format_loc, "format mismatch: '" + res + "' is declared " +
                                          std::string(format_name(*d->format)) + ", but pass '" + p.desc->name +
                                          "' writes it as " + std::string(format_name(os.format)));
        else if (!accepts(spec, *d->format))
          b.diag.error(d->format_loc, "format mismatch: '" + res + "' is declared " +
                                          std::string(format_name(*d->format)) + ", but slot '" + slot +
                                          "' of pass '" + p.desc->name + "' writes " + formats_string(spec.formats));
        else
          r.format = *d->format;
      }
      if (d->size)
        if (auto e = resolve_size(b, *d->size, res)) {
          if (os.size_fixed && !(*e == os.size))
            b.diag.error(d->size->loc, "size mismatch: '" + res + "' is declared " + extent_string(*e) + " (" +
                                           size_expr_string(*d->size) + "), but pass '" + p.desc->name +
                                           "' writes it at " + extent_string(os.size));
          else {
            r.size = *e;
            r.size_source = d->size->kind == SizeExpr::Kind::fixed ? "declared " + extent_string(*e)
                                                                   : size_expr_string(*d->size);
          }
        }
    }
    pp.outputs[slot] = add_resource(b, r);
  }
}

// The passes that read `res`, when each of them reads it through a slot that takes layers with its `read_layers`
// parameter on; empty when any reader needs the image itself (or nothing reads it).
std::vector<std::string> layer_readers(const Build& b, const std::string& res) {
  std::vector<std::string> readers;
  for (int i : b.order) {
    const ResolvedPass& r = b.passes[size_t(i)];
    for (const auto& [slot, name] : r.in) {
      if (name != res) continue;
      const SlotSpec* spec = r.type->schema.find_input(slot);
      const bool layers = spec && spec->reads_layers && r.params.has("read_layers") && r.params.flag("read_layers") &&
                          (!spec->layers_if || spec->layers_if(r.params));
      if (!layers) return {};
      if (std::find(readers.begin(), readers.end(), r.desc->name) == readers.end()) readers.push_back(r.desc->name);
    }
  }
  return readers;
}

// An output whose every reader reads the layers it is composited from is never made (PlannedResource::layers):
// the compiler leaves out its composite steps and binds the readers to the layers.
void plan_layered_outputs(Build& b, const ResolvedPass& p, const ShapeQuery& q, PlannedPass& pp) {
  if (!p.type->schema.layers) return;
  for (const auto& [slot, res] : p.out) {
    const std::vector<std::string> names = p.type->schema.layers(q, slot);
    if (names.empty() || b.outputs.count(res)) continue;
    const std::vector<std::string> readers = layer_readers(b, res);
    if (readers.empty()) continue;
    PlannedResource& r = b.plan.resources[size_t(pp.outputs.at(slot))];
    for (const std::string& n : names)
      if (auto it = pp.scratch.find(n); it != pp.scratch.end()) r.layers.push_back(it->second);
    if (r.layers.size() != names.size())
      throw std::logic_error("pass type '" + p.desc->type + "': a layer of '" + slot + "' is not a scratch image");
    std::vector<std::string> quoted;
    for (const std::string& n : readers) quoted.push_back("'" + n + "'");
    b.plan.notes.push_back("'" + res + "' is not composited: " + join(quoted, ", ") + (readers.size() == 1 ? " reads" : " read") +
                           " the " + std::to_string(names.size()) + " layers of pass '" + p.desc->name + "' directly");
  }
}

void add_steps(Build& b, const ResolvedPass& p, const ShapeQuery& q, int pass_index, PlannedPass& pp) {
  const PassSchema& schema = p.type->schema;
  std::vector<StepSpec> steps;
  if (schema.steps) {
    steps = schema.steps(q);
  } else {
    StepSpec one{"main", {}, schema.kind == PassKind::raster, schema.record, nullptr};
    for (const SlotSpec& s : schema.inputs)
      if (pp.inputs.count(s.name)) one.uses.push_back({s.name, s.use});
    for (const SlotSpec& s : schema.outputs)
      if (pp.outputs.count(s.name)) one.uses.push_back({s.name, s.use});
    steps.push_back(one);
  }
  // The composite of an output read as layers is not made.
  std::erase_if(steps, [&](const StepSpec& s) {
    if (s.composites.empty()) return false;
    auto it = pp.outputs.find(s.composites);
    return it != pp.outputs.end() && b.plan.resources[size_t(it->second)].layered();
  });
  pp.first_step = int(b.plan.steps.size());
  pp.step_count = int(steps.size());
  for (const StepSpec& s : steps) {
    // A programming error of the pass type, not of the graph: every declared step records itself.
    if (!s.record)
      throw std::logic_error("pass type '" + p.desc->type + "', step '" + s.name + "' has no record function");
    PlannedStep ps;
    ps.pass = pass_index;
    ps.name = s.name;
    ps.raster = s.raster;
    ps.record = s.record;
    ps.update = s.update;
    ps.late = s.late;
    ps.floor_bytes = s.floor_bytes;
    for (const StepUse& u : s.uses) {
      int r = -1;
      for (const auto* m : {&pp.inputs, &pp.outputs, &pp.scratch})
        if (auto it = m->find(u.binding); it != m->end()) r = it->second;
      if (r < 0) continue;  // an optional slot left unconnected
      if (use_is_buffer(u.use) != b.plan.resources[r].buffer)
        throw std::logic_error("pass type '" + p.desc->type + "', step '" + s.name + "': use '" +
                               std::string(use_name(u.use)) + "' does not fit '" + u.binding + "'");
      // An image read as layers: the step reads each layer instead.
      const std::vector<int> read = b.plan.resources[r].layered() ? b.plan.resources[r].layers : std::vector<int>{r};
      for (int x : read) {
        ps.uses.push_back({x, u.use});
        b.plan.resources[x].use_mask |= 1u << unsigned(u.use);
      }
    }
    b.plan.steps.push_back(std::move(ps));
  }
}

}  // namespace

void shape_resources(Build& b) {
  add_inputs(b);
  for (int i : b.order) {
    const ResolvedPass& p = b.passes[i];
    const PassSchema& schema = p.type->schema;
    std::map<std::string, ImageShape> shapes;
    if (!check_inputs(b, p, shapes)) continue;
    bool required_missing = false;  // reported by resolve_passes; shaping it would only cascade
    for (const SlotSpec& spec : schema.inputs) required_missing |= !spec.optional && !shapes.count(spec.name);
    if (required_missing) continue;
    for (const SlotSpec& spec : schema.inputs)
      if (!spec.same_size_as.empty() && shapes.count(spec.name) && shapes.count(spec.same_size_as) &&
          !(shapes[spec.name].size == shapes[spec.same_size_as].size))
        b.diag.error(p.in_loc.at(spec.name),
                     "size mismatch: slot '" + spec.name + "' of pass '" + p.desc->name + "' gets '" +
                         p.in.at(spec.name) + "' at " + extent_string(shapes[spec.name].size) + ", but slot '" +
                         spec.same_size_as + "' gets '" + p.in.at(spec.same_size_as) + "' at " +
                         extent_string(shapes[spec.same_size_as].size) + "; they must match");
    ShapeQuery q{p.params, shapes, b.options.display, b.options.scene != nullptr, b.options.display_profile.get()};
    q.profile_failed = b.options.display_failed;
    q.scene_failed = b.options.scene_failed;
    q.scene = b.options.scene.get();
    for (const auto& [slot, res] : p.out) q.outputs.insert(slot);
    if (schema.check)
      for (const std::string& e : schema.check(q)) b.diag.error(p.desc->loc, "pass '" + p.desc->name + "': " + e);
    if (schema.notes)
      for (const std::string& n : schema.notes(q)) b.plan.notes.push_back("pass '" + p.desc->name + "' " + n);
    const int pass_index = int(b.plan.passes.size());
    PlannedPass pp;
    pp.name = p.desc->name;
    pp.type = p.desc->type;
    pp.pass_type = p.type;
    pp.params = p.params;
    pp.loc = p.desc->loc;
    for (const auto& [slot, res] : p.in) {
      pp.inputs[slot] = b.plan.find_resource(res);
      b.plan.resources[pp.inputs[slot]].consumers.push_back(pass_index);
    }
    shape_outputs(b, p, q, pass_index, pp);
    if (schema.scratch)
      for (const ScratchSpec& s : schema.scratch(q)) {
        PlannedResource r;
        r.name = p.desc->name + "." + s.name;
        r.kind = s.persistent ? ResourceKind::history : ResourceKind::scratch;
        r.format = s.shape.format;
        r.size = s.shape.size;
        r.size_source = std::string(s.persistent ? "history" : "scratch") + " of pass '" + p.desc->name + "'";
        r.loc = p.desc->loc;
        r.producer = pass_index;
        if (s.buffer_bytes > 0) {
          r.buffer = true;
          r.bytes = s.buffer_bytes;
          r.size_source = "buffer of pass '" + p.desc->name + "'";
        }
        pp.scratch[s.name] = add_resource(b, r);
      }
    plan_layered_outputs(b, p, q, pp);
    add_steps(b, p, q, pass_index, pp);
    b.plan.passes.push_back(std::move(pp));
  }
}

}  // namespace vrg::graph::detail
