#include "commands/not_built.hpp"

#include <ostream>

namespace hexaglide::app {

ExitStatus report_not_built(int option, std::string_view name, Context& ctx) {
  ctx.err << "Option " << option << " (" << name << ") is not built yet.\n";
  return ExitStatus::no_solution;
}

ExitStatus run_workspace(const WorkspaceOptions&, Context& ctx) { return report_not_built(5, "workspace", ctx); }

}  // namespace hexaglide::app
