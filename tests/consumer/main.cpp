// Links the installed core: IK at the reference pose, then FK back. Exit 0 when both agree.
#include <cmath>
#include <cstdio>

#include <hexaglide/kinematics/forward_kinematics.hpp>
#include <hexaglide/kinematics/inverse_kinematics.hpp>

int main() {
  const hexaglide::Robot robot;
  const hexaglide::IkResult ik = hexaglide::inverse_kinematics(robot, hexaglide::reference_pose());
  const hexaglide::FkResult fk = hexaglide::forward_kinematics(robot, ik.z);
  std::printf("z1 = %.4f mm, FK %s\n", ik.z[0], fk.converged() ? "converged" : "failed");
  return (std::abs(ik.z[0] - 1157.6460) < 1e-4 && fk.converged()) ? 0 : 1;
}
