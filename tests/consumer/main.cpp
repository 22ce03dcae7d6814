// Links the installed core through its umbrella header: IK at the reference pose, FK back,
// and one step of the dynamics holding the platform still. Exit 0 when all three agree.
#include <cmath>
#include <cstdio>

#include <hexaglide/hexaglide.hpp>

int main() {
  const hexaglide::Robot robot;
  const hexaglide::IkResult ik = hexaglide::inverse_kinematics(robot, hexaglide::reference_pose());
  const hexaglide::FkResult fk = hexaglide::forward_kinematics(robot, ik.z);
  // -m g / 6 on every slider holds the reference pose (docs/model.md "Rigid-body dynamics of
  // the platform").
  hexaglide::ConstantForces hold(
      hexaglide::Vector6::Constant(-robot.parameters().platform.mass * robot.parameters().gravity / 6.0));
  hexaglide::PlatformState s = hexaglide::PlatformState::at_rest(hexaglide::reference_pose());
  const hexaglide::StepStatus step = hexaglide::rk4_step(robot, hold, 0.0, 1e-3, s);
  std::printf("z1 = %.4f mm, FK %s, drift after one step %.3g mm\n", ik.z[0], fk.converged() ? "converged" : "failed",
              (s.pose() - hexaglide::reference_pose()).norm());
  return (std::abs(ik.z[0] - 1157.6460) < 1e-4 && fk.converged() && step == hexaglide::StepStatus::ok &&
          (s.pose() - hexaglide::reference_pose()).norm() < 1e-9)
             ? 0
             : 1;
}
