#include "output/robot_file_output.hpp"

#include <fstream>
#include <sstream>

namespace hexaglide::app {

std::string robot_file_with(const std::filesystem::path& robot_file,
                            const std::function<void(nlohmann::json& root)>& fill) {
  nlohmann::json root = nlohmann::json::object();
  if (!robot_file.empty()) {
    // Already read and judged by load_robot: it is a JSON object.
    std::ifstream in(robot_file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    root = nlohmann::json::parse(text.str());
  }
  nlohmann::json legs = root.contains("legs") ? root["legs"] : nlohmann::json::array();
  legs.get_ref<nlohmann::json::array_t&>().resize(kLegs, nlohmann::json::object());
  root["legs"] = legs;
  fill(root);
  return root.dump(2) + "\n";
}

nlohmann::json json_vector(const Vector3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace hexaglide::app
