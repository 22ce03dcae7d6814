#include "commands/not_built.hpp"

#include <ostream>

namespace hexaglide::app {

ExitStatus report_not_built(int option, std::string_view name, Context& ctx) {
  ctx.err << "Option " << option << " (" << name << ") is not built yet.\n";
  return ExitStatus::no_solution;
}

ExitStatus run_fd(const FdOptions&, Context& ctx) { return report_not_built(6, "fd", ctx); }
ExitStatus run_path(const PathOptions&, Context& ctx) { return report_not_built(7, "path", ctx); }
ExitStatus run_id(const IdOptions&, Context& ctx) { return report_not_built(8, "id", ctx); }

}  // namespace hexaglide::app
