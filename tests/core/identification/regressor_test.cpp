// The regressor against the dynamics it is taken from (docs/model.md "Identification"): Y theta
// is inverse dynamics' forces for any theta, on the symmetric robot (the platform's closed-form
// Newton-Euler when nothing else has mass), on machines as built and on strongly tilted rails,
// at random poses, twists and accelerations, and at the hard edges (a bar near horizontal,
// the pitch near pi/2, a platform at rest). theta's round trip through a robot file.
#include "hexaglide/identification/regressor.hpp"

#include <random>

#include <gtest/gtest.h>

#include "as_built_robot.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/identification/dynamic_parameters.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

/// A random theta that makes a robot: masses and friction positive, a first moment a few
/// millimetres off C, an inertia tensor a random rotation of moments that satisfy the triangle
/// inequality.
DynamicParameterVector random_theta(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DynamicParameterVector theta;
  const double m = 2.0 + 3.0 * u(rng);
  theta[kPlatformMassIndex] = m;
  for (int k = 0; k < 3; ++k) theta[kFirstMomentIndex + k] = m * (-10.0 + 20.0 * u(rng));
  const double ix = 0.02 + 0.02 * u(rng), iy = 0.02 + 0.02 * u(rng);
  const Vector3 moments(ix, iy, (ix + iy) * (0.8 + 0.15 * u(rng)));
  const Matrix3 R =
      Eigen::Quaterniond(Eigen::Vector4d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized())
          .toRotationMatrix();
  const Matrix3 I = R * moments.asDiagonal() * R.transpose();
  theta.segment<6>(kInertiaIndex) << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2);
  for (int i = 0; i < kLegs; ++i)
    theta.segment<4>(leg_parameter_index(i, DynamicGroup::slider_mass)) << 0.5 + 2.0 * u(rng), 0.1 + 0.5 * u(rng),
        40.0 * u(rng), 4.0 * u(rng);
  return theta;
}

/// Random twists and accelerations of the platform's size: up to 500 mm/s and 2 rad/s, 5000
/// mm/s^2 and 20 rad/s^2.
Vector6 random_rates(std::mt19937_64& rng, double linear, double angular) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6 v;
  v << linear * u(rng), linear * u(rng), linear * u(rng), angular * u(rng), angular * u(rng), angular * u(rng);
  return v;
}

/// Y theta against actuator_loads of the robot with theta's dynamics, to 1e-9 of the forces'
/// size (Y from `geometry`, whose own masses differ).
void expect_regressor_gives_the_forces(const Robot& geometry, const Pose& q, const Vector6& twist,
                                       const Vector6& acceleration, const DynamicParameterVector& theta) {
  std::string why;
  const std::optional<RobotParameters> p = with_dynamic_parameters(geometry.parameters(), theta, &why);
  ASSERT_TRUE(p) << why;
  const Robot robot(*p);
  const std::optional<ActuatorLoads> loads = actuator_loads(robot, q, twist, acceleration);
  const std::optional<DynamicsRegressor> Y = dynamics_regressor(geometry, q, twist, acceleration);
  ASSERT_EQ(loads.has_value(), Y.has_value()) << q.transpose();
  if (!loads) return;
  const Vector6 predicted = *Y * dynamic_parameters(robot);
  const double scale = std::max(1.0, loads->forces.cwiseAbs().maxCoeff());
  EXPECT_LE((predicted - loads->forces).cwiseAbs().maxCoeff(), 1e-9 * scale)
      << "pose " << q.transpose() << "\nforces " << loads->forces.transpose() << "\nY theta " << predicted.transpose();
}

TEST(DynamicsRegressor, TimesThetaIsInverseDynamicsForcesOnEveryKindOfRobot) {
  std::mt19937_64 rng(31);
  const std::vector<Robot> robots = {Robot(), Robot(test::as_built_parameters(5)),
                                     Robot(test::strongly_tilted_parameters(6))};
  for (const Robot& geometry : robots) {
    for (int trial = 0; trial < 40; ++trial) {
      const Pose q = random_reachable_pose(geometry, rng, 0.5);
      expect_regressor_gives_the_forces(geometry, q, random_rates(rng, 500.0, 2.0), random_rates(rng, 5000.0, 20.0),
                                        random_theta(rng));
    }
  }
}

TEST(DynamicsRegressor, TimesThetaIsTheClosedFormNewtonEulerOfAPlatformAlone) {
  // Nothing but the platform, its centre of mass at C: actuator_loads takes the thesis'
  // closed form (eqs. 8.34-8.39), not the mechanism's sums the regressor is written from.
  std::mt19937_64 rng(32);
  const Robot geometry;
  for (int trial = 0; trial < 40; ++trial) {
    DynamicParameterVector theta = DynamicParameterVector::Zero();
    theta[kPlatformMassIndex] = 1.0 + 4.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    theta.segment<6>(kInertiaIndex) << 0.03, 0.025, 0.05, 0.002, -0.001, 0.0015;
    const Pose q = random_reachable_pose(geometry, rng, 0.5);
    expect_regressor_gives_the_forces(geometry, q, random_rates(rng, 500.0, 2.0), random_rates(rng, 5000.0, 20.0),
                                      theta);
  }
}

TEST(DynamicsRegressor, HoldsAtTheHardEdges) {
  std::mt19937_64 rng(33);
  const Robot geometry(test::as_built_parameters(7));
  const DynamicParameterVector theta = random_theta(rng);
  // At rest: only the weights (the friction columns are exactly zero: tanh(0) and 0 m/s).
  const Pose rest = reference_pose();
  expect_regressor_gives_the_forces(geometry, rest, Vector6::Zero(), Vector6::Zero(), theta);
  const std::optional<DynamicsRegressor> Y = dynamics_regressor(geometry, rest, Vector6::Zero(), Vector6::Zero());
  ASSERT_TRUE(Y);
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_EQ(Y->col(leg_parameter_index(i, DynamicGroup::viscous_friction)).norm(), 0.0);
    EXPECT_EQ(Y->col(leg_parameter_index(i, DynamicGroup::coulomb_friction)).norm(), 0.0);
  }
  // Gravity's share of the platform mass: the static forces of m g, which the rows' sum
  // carries (vertical rails near vertical: about g / 6 per leg at the reference pose).
  EXPECT_NEAR(-Y->col(kPlatformMassIndex).sum(), 9.81, 0.2);
  // The pitch near +-pi/2 (the roll-pitch-yaw angles' singularity does not enter a twist),
  // and a platform raised until its bars are within a few degrees of horizontal.
  for (const double ry : {1.5707, -1.5707, 1.5707963}) {
    Pose q(0.0, 0.0, 500.0, 0.0, ry, 0.0);
    if (!inverse_kinematics(geometry, q).reachable()) q = Pose(0.0, 0.0, 300.0, 0.0, ry * 0.3, 0.0);
    expect_regressor_gives_the_forces(geometry, q, random_rates(rng, 300.0, 1.0), random_rates(rng, 3000.0, 10.0),
                                      theta);
  }
  const Robot symmetric;
  for (double z = 1500.0; z < 1800.0; z += 20.0) {
    const Pose high(0.0, 0.0, z, 0.0, 0.0, 0.0);
    if (!inverse_kinematics(symmetric, high).reachable()) break;
    expect_regressor_gives_the_forces(symmetric, high, random_rates(rng, 100.0, 0.5), random_rates(rng, 1000.0, 5.0),
                                      theta);
  }
}

TEST(DynamicParameters, RoundTripThroughARobotFileWithAPayload) {
  std::mt19937_64 rng(34);
  RobotParameters p = test::as_built_parameters(8);  // with a 0.4 kg payload off C
  for (int trial = 0; trial < 20; ++trial) {
    const DynamicParameterVector theta = random_theta(rng);
    const std::optional<RobotParameters> q = with_dynamic_parameters(p, theta);
    ASSERT_TRUE(q);
    EXPECT_EQ(q->payload.mass, p.payload.mass);
    const DynamicParameterVector back = dynamic_parameters(Robot(*q));
    EXPECT_LE((back - theta).cwiseAbs().maxCoeff(), 1e-12 * theta.cwiseAbs().maxCoeff());
  }
}

TEST(DynamicParameters, ThetaThatMakesNoRobotIsNamed) {
  std::mt19937_64 rng(35);
  DynamicParameterVector theta = random_theta(rng);
  theta[leg_parameter_index(2, DynamicGroup::bar_mass)] = -0.1;
  std::string why;
  EXPECT_FALSE(with_dynamic_parameters(RobotParameters{}, theta, &why));
  EXPECT_NE(why.find("legs.3.bar_mass"), std::string::npos) << why;
  theta = random_theta(rng);
  theta[kInertiaIndex] = -0.01;
  EXPECT_FALSE(with_dynamic_parameters(RobotParameters{}, theta, &why));
  EXPECT_NE(why.find("platform.inertia"), std::string::npos) << why;
}

TEST(DynamicParameters, NamesAndGroups) {
  EXPECT_EQ(dynamic_parameter_name(0), "platform.mass");
  EXPECT_EQ(dynamic_parameter_name(kFirstMomentIndex + 2), "platform.first_moment.z");
  EXPECT_EQ(dynamic_parameter_name(kInertiaIndex + 3), "platform.inertia.xy");
  EXPECT_EQ(dynamic_parameter_name(leg_parameter_index(2, DynamicGroup::slider_mass)), "legs.3.slider_mass");
  EXPECT_EQ(dynamic_parameter_name(kDynamicParameters - 1), "legs.6.coulomb_friction");
  for (int j = 0; j < kDynamicParameters; ++j) EXPECT_EQ(dynamic_parameter_named(dynamic_parameter_name(j)), j);
  EXPECT_EQ(dynamic_parameters_selected_by("platform")->size(), 10u);
  EXPECT_EQ(dynamic_parameters_selected_by("friction")->size(), 12u);
  EXPECT_EQ(dynamic_parameters_selected_by("legs.4")->size(), 4u);
  EXPECT_EQ(dynamic_parameters_selected_by("bar_mass")->size(), 6u);
  EXPECT_FALSE(dynamic_parameters_selected_by("legs.7"));
  EXPECT_FALSE(dynamic_parameters_selected_by("platform.mas"));
}

}  // namespace
}  // namespace hexaglide
