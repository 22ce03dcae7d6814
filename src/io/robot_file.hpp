#pragma once
/// Robot parameters from a JSON file (docs/interface.md "Robot parameters").
#include <filesystem>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "hexaglide/model/robot.hpp"
#include "io/errors.hpp"

namespace hexaglide::io {

/// Robot parameters with a key that is not one of the robot file's (unknown, or a value where
/// a group of keys belongs): the InputError a design study's `vary` tells its keys apart by.
class RobotKeyError : public InputError {
 public:
  using InputError::InputError;
};

/// Parameters from JSON text: every key optional (default: the thesis' value); an unknown key,
/// a value that is not a number (an integer is fine) or a value that makes no robot
/// (find_parameter_error) throws InputError naming `source` and the key. Text that is not JSON
/// throws InputError with the parse error's line and column.
RobotParameters parse_robot_parameters(std::string_view json_text, std::string_view source);

/// The same from a JSON value already parsed (the Python module's dict): a number may be NaN
/// or infinite here, which find_parameter_error then names.
RobotParameters robot_parameters_from_json(const nlohmann::json& root, std::string_view source);

/// The same from a file; a missing or unreadable file is an InputError too.
RobotParameters load_robot_parameters(const std::filesystem::path& file);

/// The robot of `--robot FILE`, or the thesis' robot when `file` is empty.
Robot load_robot(const std::filesystem::path& file);

}  // namespace hexaglide::io
