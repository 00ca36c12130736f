// Out of memory, said with what could not be allocated. A std::bad_alloc caught at the top of a tool can only print
// "std::bad_alloc"; the code that allocates knows what it was doing.
#pragma once

#include <new>
#include <string>

#include "core/diagnostics.hpp"

namespace vrg {

// Runs f; a std::bad_alloc inside becomes vrg::RuntimeFailure("out of memory " + doing), for example "out of memory
// reading back output 'panel' (2160x1200 rgba16f, 19.8 MiB)".
template <class F>
auto with_memory_context(const std::string& doing, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    throw RuntimeFailure("out of memory " + doing);
  }
}

}  // namespace vrg
