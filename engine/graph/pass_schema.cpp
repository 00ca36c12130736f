#include "graph/pass_schema.hpp"

#include <stdexcept>

namespace vrg::graph {

namespace {
template <class T>
const T* find_named(const std::vector<T>& items, const std::string& name) {
  for (const T& i : items)
    if (i.name == name) return &i;
  return nullptr;
}
}  // namespace

const SlotSpec* PassSchema::find_input(const std::string& slot) const { return find_named(inputs, slot); }
const SlotSpec* PassSchema::find_output(const std::string& slot) const { return find_named(outputs, slot); }
const ParamSpec* PassSchema::find_param(const std::string& name) const { return find_named(params, name); }

void PassRegistry::add(PassType type) {
  if (find(type.schema.type)) throw std::logic_error("pass type '" + type.schema.type + "' registered twice");
  types_.push_back(std::move(type));
}

const PassType* PassRegistry::find(const std::string& type) const {
  for (const PassType& t : types_)
    if (t.schema.type == type) return &t;
  return nullptr;
}

std::vector<std::string> PassRegistry::type_names() const {
  std::vector<std::string> out;
  for (const PassType& t : types_)
    if (!t.schema.internal) out.push_back(t.schema.type);
  return out;
}

}  // namespace vrg::graph
