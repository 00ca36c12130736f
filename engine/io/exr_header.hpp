// A walk over an OpenEXR file's headers before OpenEXR reads them. Each attribute states its own size, and
// OpenEXR 3.1 allocates that much before it finds the file too short: a corrupt or hostile file of a few bytes can
// ask for gigabytes. The layout is the OpenEXR file format's (openexr.com, "OpenEXR File Layout"): the magic
// number, a version field with flags, then headers of attributes `name\0 type\0 size:int32 value[size]`, each
// header ending with an empty name, and a multi-part file's list of headers ending with an empty header.
#pragma once

#include <string>

namespace vrg::io {

// "" when every attribute of every header fits in the file, otherwise what does not, to follow "input 'PATH': ".
std::string exr_header_problem(const std::string& path);

}  // namespace vrg::io
