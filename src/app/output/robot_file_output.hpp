#pragma once
/// A robot file written back with values filled in (docs/interface.md "Files": calibrate's
/// calibrated_robot.json, identify's identified_robot.json): the user's file, every key of it
/// kept, with the values a command found written in, so that every command takes it.
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "hexaglide/model/types.hpp"

namespace hexaglide::app {

/// The robot file `robot_file` (already read and judged by load_robot; `{}`, the thesis'
/// robot, when empty) with `legs` an array of six objects (each leg's keys as given), changed
/// by `fill`, as text: nlohmann's dump writes each double as the shortest text that reads back
/// to it (up to 17 significant digits), so that the file loads back to the same values, bit
/// for bit.
std::string robot_file_with(const std::filesystem::path& robot_file,
                            const std::function<void(nlohmann::json& root)>& fill);

/// [x, y, z] for a robot file.
nlohmann::json json_vector(const Vector3& v);

}  // namespace hexaglide::app
