#include "cli.hpp"

#include <algorithm>
#include <istream>
#include <memory>
#include <optional>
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
#include "input/assets.hpp"
#include "input/closest_name.hpp"
#include "input/line_editor.hpp"
#include "input/value_checks.hpp"
#include "io/robot_file.hpp"
#include "man_page.hpp"
#include "menu.hpp"
#include "output/output_files.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// Where the Debian package puts the assets (cmake/packaging.cmake: share/hexaglide/assets
/// under its prefix /usr): the manual page names the installed sample files there.
constexpr const char* kPackageAssets = "/usr/share/hexaglide/assets";

/// The heading of the options every subcommand takes, listed after the subcommand's own.
constexpr const char* kCommonGroup = "Options for every subcommand";

/// docs/interface.md "Options for every subcommand", on the root (for the menu) and each
/// subcommand; all bind the same CommonOptions.
void add_common_options(CLI::App* app, CommonOptions& common) {
  const auto pixels = [](const char* what) {
    return std::string(what) + " in pixels, " + std::to_string(kMinImageSide) + " to " + std::to_string(kMaxImageSide);
  };
  app->add_option("--robot", common.robot_file, "Robot parameters (JSON); default: the thesis' robot")
      ->type_name("FILE")
      ->group(kCommonGroup);
  app->add_option("-o,--output-dir", common.output_dir, "Where files go")
      ->type_name("DIR")
      ->capture_default_str()
      ->group(kCommonGroup);
  app->add_flag("--json", common.json, "Print one JSON object on standard output instead of the report")
      ->group(kCommonGroup);
  // The range is said in the help, not as CLI11's "INT:INT in [16 - 8192]" value name.
  app->add_option("--width", common.width, pixels("Image width"))
      ->check(CLI::Range(kMinImageSide, kMaxImageSide).description(""))
      ->type_name("W")
      ->capture_default_str()
      ->group(kCommonGroup);
  app->add_option("--height", common.height, pixels("Image height"))
      ->check(CLI::Range(kMinImageSide, kMaxImageSide).description(""))
      ->type_name("H")
      ->capture_default_str()
      ->group(kCommonGroup);
  app->add_flag("--no-images", common.no_images, "Compute and report, render nothing")->group(kCommonGroup);
  app->set_version_flag("--version", std::string("hexaglide ") + HEXAGLIDE_VERSION)->group(kCommonGroup);
}

/// CLI11's help with one blank line between its sections: it ends each group with a blank
/// line and puts another between groups, which the common options' own group would double.
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    std::string help = CLI::Formatter::make_help(app, std::move(name), mode);
    for (std::size_t at = help.find("\n\n\n"); at != std::string::npos; at = help.find("\n\n\n", at)) help.erase(at, 1);
    return help;
  }
};

/// The names a typo on `app` is compared with: its shown flags' ("--pose", "-o"), or its
/// shown subcommands'.
std::vector<std::string> known_names(const CLI::App& app, bool flags) {
  std::vector<std::string> names;
  if (!flags) {
    for (const CLI::App* sub : app.get_subcommands({}))
      if (!sub->get_group().empty()) names.push_back(sub->get_name());
    return names;
  }
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_group().empty()) continue;  // hidden (--man)
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  return names;
}

/// What CLI11 refused, in the program's words (docs/interface.md "Subcommands"): an unknown
/// flag or subcommand names the closest known one and where the help is, "unknown flag --pos
/// for draw; did you mean --pose? (hexaglide draw --help lists them)"; any other refusal is
/// CLI11's sentence ("--trajectory is required").
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& e) {
  const CLI::App* chosen = &app;
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->parsed()) chosen = sub;
  const std::string help =
      " (hexaglide " + (chosen == &app ? std::string() : chosen->get_name() + " ") + "--help lists them)";
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) return e.what();
  std::vector<std::string> extras = chosen->remaining();
  if (chosen != &app)
    for (const std::string& a : app.remaining()) extras.push_back(a);
  if (extras.empty()) return e.what();
  if (chosen == &app && !extras.front().starts_with('-')) {
    const std::optional<std::string> close = closest_name(extras.front(), known_names(app, false));
    return "unknown subcommand '" + extras.front() + "'" + (close ? "; did you mean " + *close + "?" : "") + help;
  }
  // A flag first: `draw --pos 1` is about --pos, its value comes with it.
  const auto flag = std::find_if(extras.begin(), extras.end(), [](const std::string& a) { return a.starts_with('-'); });
  if (flag != extras.end()) {
    const std::string typed = flag->substr(0, flag->find('='));
    const std::string where = chosen == &app ? "" : " for " + chosen->get_name();
    const std::optional<std::string> close = closest_name(typed, known_names(*chosen, true));
    return "unknown flag " + typed + where + (close ? "; did you mean " + *close + "?" : "") + help;
  }
  return "unexpected argument '" + extras.front() + "' for " + chosen->get_name() + help;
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
      "program's bin/; " +
      std::string(kPackageAssets) +
      "/ for the Debian package).\n\n"
      "License: BSD-3-Clause.");
  app.formatter(std::make_shared<HelpFormatter>());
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
  name_values(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0 in CLI11; every other one is a bad flag.
    if (e.get_exit_code() == 0) return app.exit(e, out, err);
    err << "error: " << parse_error_message(app, e) << '\n';
    return static_cast<int>(ExitStatus::bad_input);
  }
  if (man) {
    out << man_page(app, HEXAGLIDE_VERSION, assets_directory().string(), kPackageAssets);
    return 0;
  }
  const Command* chosen = &commands.front();
  for (const Command& c : commands)
    if (c.app->parsed()) chosen = &c;
  const ExitStatus status = run_guarded(err, [&] {
    Context ctx(load_robot(common.robot_file), common, out, err);
    ctx.err_is_terminal = stderr_is_terminal;
    try {
      return announcing_written(ctx.output, [&] { return chosen->run(ctx); });
    } catch (const OptionInputError& e) {
      // An angle refused is quoted as it was typed ("got pi", not "got 3.14159"); any other
      // message stands as the command wrote it.
      if (!e.error.quote_typed) throw;
      throw InputError(describe(e.error, typed_text(*chosen->app, e.error.option)));
    }
  });
  return static_cast<int>(with_report_written(status, out, err));
}

}  // namespace hexaglide::app
