// The Utah teapot's patch data (data/utah_teapot.txt), embedded at build time so the binary needs no data files.
#pragma once

#include <string_view>

namespace vrg::scene {

// The file's text exactly as stored in the source tree.
std::string_view teapot_data_text();

}  // namespace vrg::scene
