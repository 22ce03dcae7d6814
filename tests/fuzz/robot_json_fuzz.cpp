// The robot parameter reader (docs/interface.md "Robot parameters") on arbitrary bytes: JSON or
// not, nested or not. Every input is either a robot or an InputError naming the source;
// parameters it accepts make a Robot (find_parameter_error agrees) whose inverse kinematics,
// pose check, Jacobian, forward kinematics and dynamics (the whole mechanism's, with its masses
// and friction) run at the reference pose without fault of their own (UBSan and ASan watch
// them), the holding forces finite.
#include <cmath>
#include <string>

#include "fuzz_check.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "io/errors.hpp"
#include "io/robot_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hexaglide::RobotParameters p;
  try {
    p = hexaglide::io::parse_robot_parameters(hexaglide::fuzz::as_text(data, size), "fuzz.json");
  } catch (const hexaglide::io::InputError& e) {
    const std::string message = e.what();
    HEXAGLIDE_FUZZ_CHECK(message.compare(0, 11, "fuzz.json: ") == 0);
    return 0;
  }
  HEXAGLIDE_FUZZ_CHECK(!hexaglide::find_parameter_error(p).has_value());
  const hexaglide::Robot robot(p);  // throws (a finding) if it disagrees with the reader
  const hexaglide::Pose reference(0, 0, 400, 0, 0, 0);
  const hexaglide::PoseCheck check = hexaglide::check_pose(robot, reference);
  const hexaglide::IkResult& ik = check.ik;
  for (int i = 0; i < 6; ++i) HEXAGLIDE_FUZZ_CHECK(std::isnan(ik.z[i]) || std::isfinite(ik.z[i]));
  if (check.inside()) {
    (void)hexaglide::analyse_jacobian(robot, ik);
    hexaglide::FkResult fk;
    fk.errors.reserve(101);
    hexaglide::solve_forward_kinematics(robot, hexaglide::SliderHeights(ik.z), hexaglide::FkOptions{}, fk);
    const hexaglide::Vector6 zero = hexaglide::Vector6::Zero();
    if (const auto loads = hexaglide::actuator_loads(robot, reference, zero, zero)) {
      HEXAGLIDE_FUZZ_CHECK(loads->forces.allFinite());
      hexaglide::ConstantForces hold(loads->forces);
      hexaglide::PlatformState s = hexaglide::PlatformState::at_rest(reference);
      (void)hexaglide::rk4_step(robot, hold, 0.0, 1e-3, s);
    }
  }
  return 0;
}
