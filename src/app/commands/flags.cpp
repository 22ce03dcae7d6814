#include "commands/flags.hpp"

#include <cctype>
#include <vector>

#include <CLI/CLI.hpp>

#include "input/value_checks.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

bool TextFlag::given() const { return option != nullptr && option->count() > 0; }

void add_text_flag(CLI::App* sub, const std::string& name, TextFlag& flag, const std::string& help,
                   const std::string& value) {
  flag.name = name;
  flag.option = add_text_option(sub, name, flag.text, help, value);
}

CLI::Option* add_text_option(CLI::App* sub, const std::string& name, std::string& text, const std::string& help,
                             const std::string& value) {
  CLI::Option* o = sub->add_option(name, text, help);
  if (!value.empty()) o->type_name(value);
  return o;
}

CLI::Option* add_switch(CLI::App* sub, const std::string& name, bool& on, const std::string& help) {
  return sub->add_flag(name, on, help);
}

CLI::Option* add_choice(CLI::App* sub, const std::string& name, std::string& word, const std::string& help,
                        const std::vector<std::string>& choices) {
  std::string value;
  for (const std::string& c : choices) (value += value.empty() ? "" : "|") += c;
  // The choices are the value's name: "--method newton|seed", not "TEXT:{newton,seed}".
  return sub->add_option(name, word, help)
      ->check(CLI::IsMember(choices).description(""))
      ->type_name(value)
      ->capture_default_str();
}

void name_values(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (o->get_type_name().rfind("TEXT", 0) != 0) continue;
    // The long name, else the positional's: "--kick-time" -> "KICK_TIME".
    std::string name = o->get_lnames().empty() ? o->get_name() : o->get_lnames().front();
    for (char& c : name) c = c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    o->type_name(name);
  }
  for (CLI::App* sub : app.get_subcommands({})) name_values(*sub);
}

void excludes(CLI::Option* option, CLI::Option* other) { option->excludes(other); }

void needs(CLI::Option* option, CLI::Option* other) { option->needs(other); }

void add_mp4_switches(CLI::App* sub, bool& mp4, bool& no_png, const std::string& mp4_name) {
  CLI::Option* encode = add_switch(sub, "--mp4", mp4,
                                   "Also encode " + mp4_name +
                                       " with ffmpeg from PATH, fed the frames as they are rendered (status 3 when "
                                       "it is missing)");
  needs(add_switch(sub, "--no-png", no_png, "With --mp4: only " + mp4_name + ", no PNG frames"), encode);
}

void require(CLI::Option* option) { option->required(); }

Pose pose_flag(const TextFlag& flag, const Pose& fallback) {
  return flag.given() ? parsed(flag, [](std::string_view t) { return parse_pose(t); }) : fallback;
}

Vector3 vector3_flag(const TextFlag& flag, const Vector3& fallback) {
  return flag.given() ? parsed(flag, [](std::string_view t) { return parse_vector3(t); }) : fallback;
}

Vector2 vector2_flag(const TextFlag& flag, const Vector2& fallback) {
  if (!flag.given()) return fallback;
  return parsed(flag, [](std::string_view t) {
    const std::vector<double> v = parse_vector(t, 2);
    return Vector2(v[0], v[1]);
  });
}

double number_flag(const TextFlag& flag, double fallback) {
  return flag.given() ? parsed(flag, [](std::string_view t) { return parse_scalar(t); }) : fallback;
}

long long whole_flag(const TextFlag& flag, long long fallback) {
  return flag.given() ? parsed(flag, [](std::string_view t) { return parse_whole(t); }) : fallback;
}

int int_flag(const TextFlag& flag, int fallback) {
  return flag.given() ? parsed(flag, [](std::string_view t) { return parse_int(t); }) : fallback;
}

std::uint32_t seed_flag(const TextFlag& flag, std::uint32_t fallback) {
  const long long seed = whole_flag(flag, fallback);
  if (seed < 0 || seed > 4294967295LL)
    throw InputError(flag.name + ": expected a whole number 0 to 4294967295, got " + flag.text);
  return static_cast<std::uint32_t>(seed);
}

std::string flag_value(std::span<const double> values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) (s += i == 0 ? "" : ",") += typed_number(values[i]);
  return s;
}

std::string typed_text(const CLI::App& app, const std::string& option) {
  const CLI::Option* o = app.get_option_no_throw("--" + option);
  if (o == nullptr || o->count() == 0) return {};
  return o->results().front();
}

}  // namespace hexaglide::app
