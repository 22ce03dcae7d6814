// `hexaglide path (as fd) [--point P3]` (option 7).
#include "commands/dynamics/fd_cli.hpp"
#include "commands/dynamics/path.hpp"

namespace hexaglide::app {

Command setup_path(const AddSubcommand& add_subcommand) {
  struct Flags {
    FdFlags fd;
    TextFlag point;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = add_subcommand(
      "path", "Option 7: the path of a platform point under forward dynamics: writes path.csv and path.png");
  add_fd_flags(sub, f->fd);
  add_text_flag(sub, "--point", f->point,
                "The point in platform coordinates (mm); default " + flag_value(PathOptions{}.point), "P3");
  return {sub, [f](Context& ctx) {
            PathOptions o;
            o.fd = fd_options(f->fd);
            o.point = vector3_flag(f->point, o.point);
            return run_path(o, ctx);
          }};
}

}  // namespace hexaglide::app
