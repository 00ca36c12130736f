#include "graph/pass_kernel.hpp"

#include <stdexcept>

namespace vrg::graph {

gpu::Image& KernelContext::image(const std::string& binding) const {
  gpu::Image* i = images[size_t(plan.find_resource(resource(binding).name))];
  if (!i) throw std::logic_error("pass '" + pass.name + "': '" + binding + "' has no image (read as layers, or unused)");
  return *i;
}

std::vector<gpu::Image*> KernelContext::layers(const std::string& binding) const {
  std::vector<gpu::Image*> out;
  for (int r : resource(binding).layers) out.push_back(images[size_t(r)]);
  return out;
}

const PlannedPass* KernelContext::layers_producer(const std::string& binding) const {
  const PlannedResource& r = resource(binding);
  return r.layered() ? &plan.passes[size_t(r.producer)] : nullptr;
}

gpu::Buffer& KernelContext::buffer(const std::string& binding) const {
  gpu::Buffer* b = buffers[size_t(plan.find_resource(resource(binding).name))];
  if (!b) throw std::logic_error("pass '" + pass.name + "': '" + binding + "' is not a buffer");
  return *b;
}

const PlannedResource& KernelContext::resource(const std::string& binding) const {
  for (const auto* m : {&pass.inputs, &pass.outputs, &pass.scratch})
    if (auto it = m->find(binding); it != m->end()) return plan.resources[size_t(it->second)];
  throw std::logic_error("pass '" + pass.name + "' has no connected binding '" + binding + "'");
}

bool KernelContext::connected(const std::string& binding) const {
  for (const auto* m : {&pass.inputs, &pass.outputs, &pass.scratch})
    if (m->count(binding)) return true;
  return false;
}

}  // namespace vrg::graph
