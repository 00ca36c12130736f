#include "copy_reference.hpp"

#include <stdexcept>
#include <string>

#include "core/diagnostics.hpp"
#include "graph/context.hpp"
#include "passes/builtin.hpp"

namespace vrg::tool {

graph::Plan copy_reference_plan(Extent size) {
  const std::string text = "vrgraph: 1\n"
                           "resources: {image: {format: rgba16f}, copied: {format: rgba16f}}\n"
                           "passes:\n"
                           "  - {name: image, type: pattern, out: {dst: image}, params: {kind: noise, size: [" +
                           std::to_string(size.width) + ", " + std::to_string(size.height) +
                           "]}}\n"
                           "  - {name: " + std::string(kCopyReferencePass) +
                           ", type: copy, in: {src: image}, out: {dst: copied}}\n"
                           "outputs: [copied]\n";
  Diagnostics diag;
  auto plan = graph::compile_graph_text(text, "<copy reference>", {}, passes::builtin_registry(), diag);
  if (!plan) throw std::logic_error("copy reference graph: " + diag.format());
  return std::move(*plan);
}

}  // namespace vrg::tool
