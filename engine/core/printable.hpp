// Text from files, names and the command line, made safe to print and to put in JSON. A graph name or a --set value
// can hold terminal escape sequences or bytes that are not UTF-8; echoed raw, the first would drive the user's
// terminal and the second makes a JSON encoder refuse the whole document.
#pragma once

#include <string>
#include <string_view>

namespace vrg {

// Valid UTF-8 passes through; control characters (C0 including newline and tab, DEL, C1) and every byte that is not
// part of valid UTF-8 become `\xNN`. For one-line things: names, paths, messages.
std::string printable(std::string_view text);

// printable() for a multi-line report: keeps its line breaks and nothing else.
std::string printable_text(std::string_view text);

// Valid UTF-8 passes through, control characters included (a JSON encoder escapes those itself); each byte that is
// not part of valid UTF-8 becomes the text `\xNN`.
std::string valid_utf8(std::string_view text);

}  // namespace vrg
