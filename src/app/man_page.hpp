#pragma once
/// The manual page hexaglide(1), made from the command line's own text: the same
/// descriptions, options, defaults and footer that `--help` prints, so that a subcommand added
/// to cli.cpp is in the manual without a word written twice. Printed by the hidden flag
/// `--man`, which the build runs to make hexaglide.1.
#include <string>

namespace CLI {
class App;
}

namespace hexaglide::app {

/// The troff (man macros) text of the page for `app`, the root of the command line:
/// NAME and DESCRIPTION from its description ("name: summary" on the first line), OPTIONS
/// (the root's), SUBCOMMANDS (each with its description and the options the root does not
/// have), then one section per paragraph of the footer that starts with "Heading: ".
/// `version` goes in the page's header. The page is the installed program's: the running
/// program's assets folder (`assets_here`, the build tree's when the build makes the page) is
/// written as `assets_installed` wherever a text names it (a default sample file).
std::string man_page(const CLI::App& app, const std::string& version, const std::string& assets_here,
                     const std::string& assets_installed);

}  // namespace hexaglide::app
