// JSON documents as the tools print them. Names and paths come from the user and can hold bytes that are not UTF-8,
// which nlohmann::json refuses to encode (it throws, and the tool would exit 1 over a file name).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace vrg {

// j.dump(indent) after passing every string and key through valid_utf8() (core/printable.hpp).
std::string json_text(const nlohmann::json& j, int indent = 2);

}  // namespace vrg
