#pragma once
/// The flag helpers the commands' set-ups share (commands/*/<name>_cli.cpp): flags kept as
/// text and parsed by the value parser after CLI11 (docs/interface.md "What a value may be"),
/// so that CLI11 never splits `200,100,400,pi/6,0,0` at its commas, and a bad value names its
/// flag. Ranges are not checked here: each command's find_..._error does, for every caller.
///
/// The few CLI11 calls the set-ups make are here too, so that CLI11 (header-only, and 15 s of
/// compiling for each file that adds an option) is compiled once, in flags.cpp, instead of in
/// every set-up.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "exit_status.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "input/values.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace hexaglide::app {

/// A flag's text, as typed.
struct TextFlag {
  std::string name;  ///< "--pose"
  std::string text;
  CLI::Option* option = nullptr;
  bool given() const;
};

/// Adds `flag` to `sub` as the option `name` ("--pose"), its help naming the value it takes
/// `value` ("POSE", "MM", "RAD": docs/interface.md "Subcommands"); none given, the flag's own
/// name (name_values).
void add_text_flag(CLI::App* sub, const std::string& name, TextFlag& flag, const std::string& help,
                   const std::string& value = {});
/// Adds the option `name` whose text is used as it is (a file, a word), taking `value` ("FILE").
CLI::Option* add_text_option(CLI::App* sub, const std::string& name, std::string& text, const std::string& help,
                             const std::string& value = {});
/// Adds the flag `name`, without a value.
CLI::Option* add_switch(CLI::App* sub, const std::string& name, bool& on, const std::string& help);
/// Adds the option `name`, one of `choices` (the help shows them as its value, "newton|seed",
/// and the default `word`).
CLI::Option* add_choice(CLI::App* sub, const std::string& name, std::string& word, const std::string& help,
                        const std::vector<std::string>& choices);
/// Every option of `app` and of its subcommands that CLI11 would show as taking `TEXT` (no
/// value name given) takes its own name instead: `--kick-time KICK_TIME`. cli.cpp calls it
/// once all subcommands are set up, so that a new one never shows `TEXT`.
void name_values(CLI::App& app);

/// `option` cannot be given with `other`: CLI11 refuses the pair (bad input).
void excludes(CLI::Option* option, CLI::Option* other);
/// `option` is only taken with `other`.
void needs(CLI::Option* option, CLI::Option* other);
/// `option` must be given.
void require(CLI::Option* option);
/// Adds `--mp4` (also encode `mp4_name` with ffmpeg from PATH) and `--no-png` (only the mp4,
/// no PNG frames; it needs `--mp4`).
void add_mp4_switches(CLI::App* sub, bool& mp4, bool& no_png, const std::string& mp4_name);

/// The flag's text parsed by `parse(std::string_view)`, a bad value's message naming the flag
/// (InputError "--pose: expected 6 values, got 5").
template <class Parse>
auto parsed(const TextFlag& flag, Parse&& parse) {
  try {
    return parse(std::string_view(flag.text));
  } catch (const ValueError& e) {
    throw InputError(flag.name + ": " + e.what());
  }
}

/// The flag's value, or `fallback` when it was not given.
Pose pose_flag(const TextFlag& flag, const Pose& fallback);
Vector3 vector3_flag(const TextFlag& flag, const Vector3& fallback);
Vector2 vector2_flag(const TextFlag& flag, const Vector2& fallback);
double number_flag(const TextFlag& flag, double fallback);
/// A whole number (parse_whole).
long long whole_flag(const TextFlag& flag, long long fallback);
/// A whole number as an int (parse_int).
int int_flag(const TextFlag& flag, int fallback);
/// A random seed: a whole number 0 to 4294967295 (InputError naming the flag otherwise).
std::uint32_t seed_flag(const TextFlag& flag, std::uint32_t fallback);

/// Values as a flag takes them, for a help text's default: "0,0,400,0,0,0" (typed_number).
std::string flag_value(std::span<const double> values);
template <class Vector>
std::string flag_value(const Vector& v) {
  return flag_value(std::span<const double>(v.data(), static_cast<std::size_t>(v.size())));
}

/// The text `option` (without its dashes) was given with on `app`, or nothing: what an
/// OptionError quotes on the command line.
std::string typed_text(const CLI::App& app, const std::string& option);

}  // namespace hexaglide::app
