#pragma once
/// The small JSON files users give (the robot file, the tolerances file): read whole with a cap
/// on their size, parsed with the parser's message made readable.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace hexaglide::io {

/// A parameter file is a few hundred bytes; the cap keeps /dev/zero or a wrong file from
/// filling the memory.
inline constexpr std::size_t kMaxParameterFileSize = std::size_t{1} << 20;

/// The text of `file`, or InputError naming it as "`what` 'FILE'" (e.g. "robot file"): a
/// directory, a file that cannot be read, one larger than kMaxParameterFileSize.
std::string read_parameter_file(const std::filesystem::path& file, std::string_view what);

/// `text` parsed, or InputError "SOURCE: not valid JSON: parse error at line 2, column 5: ...".
nlohmann::json parse_json_text(std::string_view text, std::string_view source);

}  // namespace hexaglide::io
