// Small string helpers shared by the tools and the graph reports.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vrg {

std::string join(const std::vector<std::string>& parts, std::string_view separator);
std::string quoted_list(const std::vector<std::string>& names);  // 'a', 'b', 'c'
std::string human_bytes(uint64_t bytes);                          // "15.8 MiB"
std::string fixed(double value, int decimals);                    // printf("%.*f")
std::string csv_quoted(std::string_view field);                   // "a ""b"" c": a CSV field, quotes doubled
// A number quoted in a message, as the user would write it: `digits` significant digits, trailing zeros dropped
// ("40", "39.999", "1e+300", "inf"), never the 300 digits "%f" prints for 1e300.
std::string short_number(double value, int digits = 6);

}  // namespace vrg
