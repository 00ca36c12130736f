#include "core/json_text.hpp"

#include "core/printable.hpp"

namespace vrg {
namespace {

nlohmann::json with_valid_utf8(const nlohmann::json& j) {
  if (j.is_string()) return valid_utf8(j.get_ref<const std::string&>());
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const nlohmann::json& item : j) out.push_back(with_valid_utf8(item));
    return out;
  }
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[valid_utf8(it.key())] = with_valid_utf8(it.value());
    return out;
  }
  return j;
}

}  // namespace

std::string json_text(const nlohmann::json& j, int indent) { return with_valid_utf8(j).dump(indent); }

}  // namespace vrg
