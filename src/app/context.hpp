#pragma once
/// What every run function gets: the robot, the options common to all subcommands
/// (docs/interface.md "Subcommands"), the output streams and the output directory.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>

#include "hexaglide/model/robot.hpp"
#include "output/output_files.hpp"

namespace hexaglide::render {
class Renderer;
}

namespace hexaglide::app {

/// Options for every subcommand (docs/interface.md "Subcommands": `--robot`, `-o`, `--json`,
/// `--width`, `--height`, `--no-images`).
struct CommonOptions {
  std::filesystem::path robot_file;  ///< empty: the thesis' robot
  std::filesystem::path output_dir = "hexaglide_output";
  bool json = false;  ///< one JSON object on stdout instead of the report
  int width = 1024;   ///< image size in pixels
  int height = 768;
  bool no_images = false;  ///< compute and report, render nothing
};

/// The environment of one run: built once by the CLI (or the menu) and handed to run_x().
struct Context {
  Context(Robot robot_, CommonOptions common_, std::ostream& out_, std::ostream& err_)
      : robot(std::move(robot_)),
        common(std::move(common_)),
        out(out_),
        err(err_),
        output(common.output_dir, common.json ? nullptr : &out_) {}

  const Robot robot;
  const CommonOptions common;
  std::ostream& out;  ///< the report, or the JSON object with --json
  std::ostream& err;  ///< errors, warnings
  OutputDir output;   ///< every file goes through here (atomic, announced, listed)
  /// Standard error is a terminal: long runs (the video) show a progress line there.
  bool err_is_terminal = false;
  /// The process' one renderer, made by the first picture (pictures.hpp: renderer()) and kept
  /// for the next ones (creating it costs about 0.1 s).
  std::shared_ptr<render::Renderer> renderer_slot;
};

}  // namespace hexaglide::app
