#include "cli.hpp"

#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/ball/ball.hpp"
#include "commands/calibration/accuracy.hpp"
#include "commands/calibration/calibrate.hpp"
#include "commands/command.hpp"
#include "commands/design/sweep.hpp"
#include "commands/dynamics/fd.hpp"
#include "commands/dynamics/id.hpp"
#include "commands/dynamics/path.hpp"
#include "commands/feasibility/check.hpp"
#include "commands/flags.hpp"
#include "commands/identification/identify.hpp"
#include "commands/kinematics/batch_ik.hpp"
#include "commands/kinematics/draw.hpp"
#include "commands/kinematics/fk.hpp"
#include "commands/kinematics/jacobian.hpp"
#include "commands/kinematics/video.hpp"
#include "commands/workspace/certify.hpp"
#include "commands/workspace/singularities.hpp"
#include "commands/workspace/workspace.hpp"
#include "input/line_editor.hpp"
#include "input/robot_file.hpp"
#include "input/value_checks.hpp"
#include "man_page.hpp"
#include "menu.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// docs/interface.md "Options for every subcommand", on the root (for the menu) and each
/// subcommand; all bind the same CommonOptions.
void add_common_options(CLI::App* app, CommonOptions& common) {
  app->add_option("--robot", common.robot_file, "Robot parameters (JSON); default: the thesis' robot");
  app->add_option("-o,--output-dir", common.output_dir, "Where files go")->capture_default_str();
  app->add_flag("--json", common.json, "Print one JSON object on standard output instead of the report");
  app->add_option("--width", common.width, "Image width in pixels")
      ->check(CLI::Range(kMinImageSide, kMaxImageSide))
      ->capture_default_str();
  app->add_option("--height", common.height, "Image height in pixels")
      ->check(CLI::Range(kMinImageSide, kMaxImageSide))
      ->capture_default_str();
  app->add_flag("--no-images", common.no_images, "Compute and report, render nothing");
  app->set_version_flag("--version", std::string("hexaglide ") + HEXAGLIDE_VERSION);
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::istream& in, std::ostream& out, std::ostream& err,
            bool stdin_is_terminal, bool stderr_is_terminal, bool edit_lines) {
  CLI::App app{
      "hexaglide: kinematic and dynamic analysis of the Hexaglide parallel robot (the thesis' MainHexaglide).\n"
      "Without a subcommand: the interactive menu.",
      "hexaglide"};
  // The footer ends --help and makes the last sections of the manual page (man_page.hpp:
  // a paragraph "Heading: text" is a section).
  app.footer(
      "Exit status: 0 done; 1 no solution (an unreachable pose, forward kinematics that did not converge); 2 bad "
      "input (a flag, a value, a file, robot parameters); 3 an output could not be written (also: the pictures "
      "cannot be made); 4 an internal error (a bug: please report it). The piped menu exits with the highest "
      "status it met.\n\n"
      "Environment: HEXAGLIDE_OSMESA names the OSMesa library the pictures are drawn with (default " +
      std::string(HEXAGLIDE_OSMESA_SONAME) +
      ", Debian package libosmesa6; it is loaded by the first picture only). XDG_STATE_HOME (or HOME): the menu "
      "at a terminal keeps its answers in $XDG_STATE_HOME/hexaglide/, else ~/.local/state/hexaglide/, one "
      "history per kind of prompt, recalled with the up arrow. The line editor reads ~/.editrc.\n\n"
      "Files: the sample trajectories are in share/hexaglide/assets/trajectories/ of the installation (beside the "
      "program's bin/; /usr/share/hexaglide/assets/ for the Debian package).\n\n"
      "License: BSD-3-Clause.");
  CommonOptions common;
  add_common_options(&app, common);
  app.require_subcommand(0, 1);
  bool man = false;
  app.add_flag("--man", man, "Print the manual page (troff), made from this help")->group("");

  const AddSubcommand add_subcommand = [&app, &common](const std::string& name, const std::string& description) {
    CLI::App* sub = app.add_subcommand(name, description);
    add_common_options(sub, common);
    return sub;
  };
  const Runner menu = [&in, stdin_is_terminal, edit_lines](Context& ctx) {
    if (ctx.common.json) throw InputError("--json is for the subcommands; the menu prints its report");
    // Piped input never sets libedit up (nor writes a history): transcripts stay byte for byte.
    std::unique_ptr<LineEditor> editor;
    if (stdin_is_terminal && edit_lines) editor = LineEditor::open(history_directory());
    Prompter prompter(in, ctx.out, ctx.err, stdin_is_terminal, editor.get());
    return run_menu(ctx, prompter);
  };
  std::vector<Command> commands{{add_subcommand("menu", "The interactive menu (the default)"), menu}};
  for (const auto setup : {&setup_draw, &setup_fk, &setup_video, &setup_jacobian, &setup_workspace,
                           &setup_singularities, &setup_fd, &setup_path, &setup_id, &setup_ik, &setup_certify,
                           &setup_ball, &setup_check, &setup_sweep, &setup_calibrate, &setup_accuracy, &setup_identify})
    commands.push_back(setup(add_subcommand));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0 in CLI11; every other one is a bad flag.
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : static_cast<int>(ExitStatus::bad_input);
  }
  if (man) {
    out << man_page(app, HEXAGLIDE_VERSION);
    return 0;
  }
  const Command* chosen = &commands.front();
  for (const Command& c : commands)
    if (c.app->parsed()) chosen = &c;
  const ExitStatus status = run_guarded(err, [&] {
    Context ctx(load_robot(common.robot_file), common, out, err);
    ctx.err_is_terminal = stderr_is_terminal;
    try {
      return chosen->run(ctx);
    } catch (const OptionInputError& e) {
      // An angle refused is quoted as it was typed ("got pi", not "got 3.14159").
      throw InputError(describe(e.error, typed_text(*chosen->app, e.error.option)));
    }
  });
  return static_cast<int>(with_report_written(status, out, err));
}

}  // namespace hexaglide::app
