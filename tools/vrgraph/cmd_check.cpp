#include <cstdio>

#include "commands.hpp"
#include "core/json_text.hpp"
#include "core/printable.hpp"
#include "graph/report.hpp"

namespace vrg::tool {

int cmd_check(const GraphArgs& args, bool json) {
  const GraphSession s = open_graph(args, false);
  if (json) std::printf("%s\n", json_text(graph::plan_json(s.plan)).c_str());
  else std::printf("%s", printable_text(graph::plan_text(s.plan)).c_str());
  return 0;
}

int finish_with_validation(int status, int validation_errors) {
  if (validation_errors > 0) {
    std::fprintf(stderr, "vrgraph: error: %d Vulkan validation error%s (see above)\n", validation_errors,
                 validation_errors == 1 ? "" : "s");
    return 1;
  }
  return status;
}

}  // namespace vrg::tool
