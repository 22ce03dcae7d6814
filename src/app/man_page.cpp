#include "man_page.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace hexaglide::app {
namespace {

/// Text made safe for troff: backslashes doubled, '-' as \- (a real minus, which man pages
/// want for options), a line starting with '.' or '\'' protected by \&.
std::string escaped(std::string_view text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
    line_start = c == '\n';
  }
  return out;
}

/// The options of `app` shown by --help (hidden ones have no group), minus those named in `skip`.
std::vector<const CLI::Option*> shown_options(const CLI::App& app, const std::set<std::string>& skip) {
  return app.get_options(
      [&skip](const CLI::Option* o) { return !o->get_group().empty() && skip.count(o->get_name(false, true)) == 0; });
}

/// One option as a tagged paragraph: its names and value type, then its description and
/// default, as --help gives them.
void put_option(std::string& page, const CLI::Option& o) {
  std::string names;
  const std::string all = o.get_name(false, true);
  for (std::size_t start = 0; start <= all.size();) {
    const std::size_t comma = std::min(all.find(',', start), all.size());
    if (!names.empty()) names += ", ";
    names += "\\fB" + escaped(std::string_view(all).substr(start, comma - start)) + "\\fR";
    start = comma + 1;
  }
  const std::string type = o.get_option_text().empty() ? o.get_type_name() : o.get_option_text();
  if (o.get_items_expected() != 0 && !type.empty()) names += " \\fI" + escaped(type) + "\\fR";
  page += ".TP\n" + names + "\n" + escaped(o.get_description());
  if (!o.get_default_str().empty()) page += " (default: " + escaped(o.get_default_str()) + ")";
  page += "\n";
}

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

/// The footer's paragraphs (blank-line separated); one that starts "Heading: " (capital
/// first, no sentence before the colon) becomes a section of that name.
void put_footer(std::string& page, std::string_view footer) {
  while (!footer.empty()) {
    const std::size_t end = std::min(footer.find("\n\n"), footer.size());
    std::string_view paragraph = footer.substr(0, end);
    footer.remove_prefix(std::min(end + 2, footer.size()));
    if (paragraph.empty()) continue;
    const std::size_t colon = paragraph.find(": ");
    if (colon != std::string_view::npos && colon < 40 && std::isupper(static_cast<unsigned char>(paragraph[0])) &&
        paragraph.substr(0, colon).find_first_of(".,;") == std::string_view::npos) {
      page += ".SH " + escaped(upper(paragraph.substr(0, colon))) + "\n";
      paragraph.remove_prefix(colon + 2);
    } else {
      page += ".PP\n";
    }
    page += escaped(paragraph) + "\n";
  }
}

}  // namespace

std::string man_page(const CLI::App& app, const std::string& version, const std::string& assets_here,
                     const std::string& assets_installed) {
  const std::string name = app.get_name();
  const std::string description_text = app.get_description();
  const std::string_view description = description_text;
  const std::size_t first_end = std::min(description.find('\n'), description.size());
  std::string_view summary = description.substr(0, first_end);
  if (summary.starts_with(name + ": ")) summary.remove_prefix(name.size() + 2);
  std::string_view rest = description.substr(std::min(first_end + 1, description.size()));

  std::string page;
  page += ".TH " + upper(name) + " 1 \"\" \"" + escaped(name + " " + version) + "\" \"User Commands\"\n";
  page += ".SH NAME\n" + escaped(name) + " \\- " + escaped(summary) + "\n";
  page += ".SH SYNOPSIS\n.B " + escaped(name) + "\n[\\fIOPTIONS\\fR] [\\fISUBCOMMAND\\fR [\\fIOPTIONS\\fR]]\n";
  page += ".SH DESCRIPTION\n" + escaped(summary.empty() ? description : summary) + "\n";
  if (!rest.empty()) page += ".PP\n" + escaped(rest) + "\n";

  page += ".SH OPTIONS\n";
  std::set<std::string> common;
  for (const CLI::Option* o : shown_options(app, {})) {
    put_option(page, *o);
    common.insert(o->get_name(false, true));
  }

  page += ".SH SUBCOMMANDS\nEach takes the options above too.\n";
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_group().empty()) continue;  // hidden
    page += ".SS \"" + escaped(name + " " + sub->get_name()) + "\"\n" + escaped(sub->get_description()) + "\n";
    for (const CLI::Option* o : shown_options(*sub, common)) put_option(page, *o);
  }
  const std::string footer = app.get_footer();
  put_footer(page, footer);
  const std::string here = escaped(assets_here), installed = escaped(assets_installed);
  for (std::size_t at = page.find(here); !here.empty() && at != std::string::npos; at = page.find(here, at))
    page.replace(at, here.size(), installed), at += installed.size();
  return page;
}

}  // namespace hexaglide::app
