#pragma once
/// A subcommand as the command line wires it (cli.cpp): each command's own file
/// commands/<subject>/<name>_cli.cpp sets up its flags with setup_<name>(), which returns its
/// CLI11 app and what runs when it was chosen.
#include <functional>
#include <string>

#include "context.hpp"
#include "exit_status.hpp"

namespace CLI {
class App;
}

namespace hexaglide::app {

/// What runs when a subcommand was chosen: after CLI11 is done, so that a bad value is
/// reported by the value parser (or the options' find_..._error), naming the flag.
using Runner = std::function<ExitStatus(Context&)>;

struct Command {
  CLI::App* app;
  Runner run;
};

/// Adds a subcommand `name` with its description and the options common to every
/// subcommand (cli.cpp), and returns it for the command's own flags.
using AddSubcommand = std::function<CLI::App*(const std::string& name, const std::string& description)>;

}  // namespace hexaglide::app
