#include "graph_session.hpp"

#include <map>
#include <random>

#include "core/spelling.hpp"
#include "graph/compiler.hpp"
#include "graph/context.hpp"
#include "graph/loader.hpp"
#include "graph/overrides.hpp"
#include "io/exr.hpp"
#include "passes/builtin.hpp"

namespace vrg::tool {

std::pair<std::string, std::string> split_binding(const std::string& text, const std::string& option,
                                                  const std::string& form) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(option + " " + text + ": expected " + form);
  return {text.substr(0, eq), text.substr(eq + 1)};
}

GraphSession open_graph(const GraphArgs& args, bool read_pixels) {
  Diagnostics diag;
  GraphSession s;
  s.desc = graph::load_graph_file(args.graph, diag);
  if (diag.has_errors()) throw InputError(diag);
  graph::apply_overrides(s.desc, args.sets, diag);
  if (!args.profile.empty()) s.desc.display = graph::NamedRef{args.profile, {"--profile " + args.profile, 0, 0}};

  graph::CompileOptions options = graph::graph_context(s.desc, passes::builtin_registry(), graph::default_config_dirs(), diag);
  std::vector<std::string> input_names;
  for (const graph::InputDesc& in : s.desc.inputs) input_names.push_back(in.name);
  std::map<std::string, std::string> bound;  // input name -> the --input that bound it
  for (const std::string& binding : args.inputs) {
    auto [name, file] = split_binding(binding, "--input");
    if (auto [it, fresh] = bound.emplace(name, binding); !fresh) {
      diag.error({"--input " + binding, 0, 0}, "input '" + name + "' is bound twice: by --input " + it->second +
                                                   " and by --input " + binding);
      continue;
    }
    const graph::InputDesc* in = nullptr;
    for (const graph::InputDesc& d : s.desc.inputs)
      if (d.name == name) in = &d;
    if (!in) {
      diag.error({"--input " + binding, 0, 0}, "the graph has no input named '" + name + "'" +
                                                   did_you_mean(name, input_names));
      continue;
    }
    try {
      if (read_pixels) {
        io::ImageF img = in->channels == graph::InputChannels::z ? io::read_exr_depth(file) : io::read_exr_rgba(file);
        if (const size_t bad = img.nonfinite_count())
          diag.warning({file, 0, 0}, "input '" + name + "' has " + std::to_string(bad) + " NaN or Inf values");
        options.input_sizes[name] = img.extent();
        s.input_images[name] = std::move(img);
      } else {
        const io::ExrInfo info = io::read_exr_info(file);
        options.input_sizes[name] = info.size;
      }
    } catch (const InputError& e) {
      diag.append(e.diagnostics());
    }
  }
  options.readback_every_frame = args.readback_every_frame;
  for (const auto& [name, desc] : args.imports) options.imports[name] = desc;
  for (const std::string& binding : args.swapchains) {
    auto [name, format] = split_binding(binding, "--swapchain", "OUTPUT=FORMAT");
    const auto f = parse_import_format(format);
    if (!f) {
      diag.error({"--swapchain " + binding, 0, 0}, "unknown format '" + format + "'; expected bgra8_srgb, bgra8, "
                                                   "rgba8_srgb, rgba8 or rgba16f");
      continue;
    }
    // What a swapchain of that format offers: color-attachment and transfer usage, a different image each frame,
    // arriving undefined and presented afterwards.
    graph::ImportDesc d;
    d.format = *f;
    d.usage = graph::import_color_attachment | graph::import_transfer_dst;
    d.rotating = true;
    d.leave = graph::Layout::present_src;
    options.imports[name] = d;
  }
  auto plan = graph::compile_graph(s.desc, passes::builtin_registry(), options, diag);
  if (diag.has_errors() || !plan) throw InputError(diag);
  for (const Diagnostic& d : diag.all()) std::fprintf(stderr, "%s\n", format_diagnostic(d).c_str());
  s.plan = std::move(*plan);
  return s;
}

graph::FrameSourceOptions MotionArgs::options() const {
  graph::FrameSourceOptions o = source;
  if (!motion.empty()) o.motion = motion;
  if (!pose_path.empty()) o.pose_path = pose_path;
  if (!gaze_path.empty()) o.gaze_path = gaze_path;
  return o;
}

std::vector<std::string> fill_missing_inputs(GraphSession& s) {
  std::vector<std::string> filled;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (const graph::PlannedResource& r : s.plan.resources) {
    if (r.kind != graph::ResourceKind::input || s.input_images.count(r.name)) continue;
    io::ImageF img = io::ImageF::filled(r.size.width, r.size.height, format_channels(r.format));
    for (float& v : img.data) v = u(rng);
    s.input_images[r.name] = std::move(img);
    filled.push_back(r.name);
  }
  return filled;
}

}  // namespace vrg::tool
