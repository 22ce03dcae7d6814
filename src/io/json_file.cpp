#include "io/json_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "io/errors.hpp"

namespace hexaglide::io {

std::string read_parameter_file(const std::filesystem::path& file, std::string_view what) {
  const std::string named = std::string(what) + " '" + file.string() + "'";
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError("cannot read " + named + ": it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + named + ": " + std::strerror(errno));
  std::string text(kMaxParameterFileSize + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError("cannot read " + named + ": read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxParameterFileSize) throw InputError(named + " is larger than 1 MiB: not a parameter file");
  return text;
}

nlohmann::json parse_json_text(std::string_view text, std::string_view source) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    // A parse_error reads "[json.exception.parse_error.101] parse error at line 2, column 5: ...";
    // a number too large for a double ("1e400") is an out_of_range error while parsing.
    std::string message = e.what();
    const std::size_t at = message.find("] ");
    if (at != std::string::npos) message.erase(0, at + 2);
    throw InputError(std::string(source) + ": not valid JSON: " + message);
  }
}

}  // namespace hexaglide::io
