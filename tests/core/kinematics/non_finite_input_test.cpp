// The core on its own, as a controller links it: IK, the Jacobian and FK called with NaN,
// infinite and absurdly large inputs through the public headers only. Each gets its documented
// status, and no NaN is ever given as a result.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "singular_poses.hpp"
#include "thesis_values.hpp"

namespace hexaglide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();

const double kNonFinite[] = {kNaN, kInf, -kInf};
/// Finite but absurd: near the ends of double's range, and the smallest subnormal.
const double kExtreme[] = {kMax, -kMax, 1e300, -1e300, 1e155, std::numeric_limits<double>::denorm_min()};

/// The reference pose with coordinate k replaced by v.
Pose reference_with(int k, double v) {
  Pose q = reference_pose();
  q[k] = v;
  return q;
}

TEST(NonFiniteInput, IkOfANonFinitePoseIsItsOwnFaultOnEveryLeg) {
  const Robot robot;
  for (double bad : kNonFinite)
    for (int k = 0; k < 6; ++k) {
      const IkResult ik = inverse_kinematics(robot, reference_with(k, bad));
      EXPECT_FALSE(ik.reachable()) << k << " " << bad;
      EXPECT_FALSE(ik.intersects()) << k << " " << bad;
      for (int i = 0; i < kLegs; ++i) {
        EXPECT_EQ(ik.faults[i], LegFault::non_finite_pose) << "coordinate " << k << " = " << bad << ", leg " << i + 1;
        // Documented: no height is made up for a pose that is not a number.
        EXPECT_TRUE(std::isnan(ik.z[i]));
      }
    }
  EXPECT_EQ(describe(LegFault::non_finite_pose), "the pose is not finite (NaN or infinite)");
}

// A finite pose, however absurd, gives finite heights: reachable, or a fault per leg.
TEST(NonFiniteInput, IkOfAnExtremeFinitePoseIsFiniteAndNamesItsFaults) {
  const Robot robot;
  for (double v : kExtreme)
    for (int k = 0; k < 6; ++k) {
      const IkResult ik = inverse_kinematics(robot, reference_with(k, v));
      EXPECT_TRUE(ik.z.allFinite()) << "coordinate " << k << " = " << v << ": " << ik.z.transpose();
      for (int i = 0; i < kLegs; ++i) EXPECT_NE(ik.faults[i], LegFault::non_finite_pose);
      if (k < 3 && std::abs(v) > 1e6) {
        EXPECT_FALSE(ik.reachable()) << "coordinate " << k << " = " << v;
      }
    }
  // Far along x every bar misses its rail; far up or down every slider is off its rail.
  for (LegFault f : inverse_kinematics(robot, reference_with(0, kMax)).faults) EXPECT_EQ(f, LegFault::no_intersection);
  for (LegFault f : inverse_kinematics(robot, reference_with(2, kMax)).faults) EXPECT_EQ(f, LegFault::above_rail);
  for (LegFault f : inverse_kinematics(robot, reference_with(2, -kMax)).faults) EXPECT_EQ(f, LegFault::below_rail);
}

TEST(NonFiniteInput, JacobianOfANonFinitePoseIsUndefined) {
  const Robot robot;
  for (double bad : kNonFinite)
    for (int k = 0; k < 6; ++k) {
      const Pose q = reference_with(k, bad);
      EXPECT_FALSE(inverse_jacobian(robot, q).has_value()) << k << " " << bad;
      EXPECT_FALSE(analyse_jacobian(robot, q).has_value()) << k << " " << bad;
      const IkResult ik = inverse_kinematics(robot, q);
      EXPECT_FALSE(inverse_jacobian(robot, ik).has_value());
      EXPECT_FALSE(analyse_jacobian(robot, ik).has_value());
      // Documented: 0, never NaN, for the result of a pose that is not finite.
      EXPECT_EQ(phi_q_reciprocal_condition(robot, ik), 0.0);
    }
}

/// Every figure of an analysis is finite, but the condition numbers, which may be +infinity.
void expect_no_nan(const JacobianAnalysis& a) {
  EXPECT_TRUE(a.jinv.allFinite());
  EXPECT_TRUE(a.phi_q.allFinite());
  EXPECT_TRUE(a.phi_lambda.allFinite());
  EXPECT_TRUE(std::isfinite(a.det_phi_q));
  EXPECT_TRUE(std::isfinite(a.scaled_det_phi_q));
  EXPECT_FALSE(std::isnan(a.condition_number));
  EXPECT_FALSE(std::isnan(a.phi_q_condition_number));
  EXPECT_GE(a.condition_number, 1.0);
  EXPECT_GE(a.phi_q_condition_number, 1.0);
}

TEST(NonFiniteInput, JacobianOfAnExtremeFinitePoseIsUndefinedOrFinite) {
  const Robot robot;
  int defined = 0;
  for (double v : kExtreme)
    for (int k = 0; k < 6; ++k) {
      const Pose q = reference_with(k, v);
      const std::optional<Matrix6> jinv = inverse_jacobian(robot, q);
      const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, q);
      ASSERT_EQ(jinv.has_value(), a.has_value());
      if (!a) continue;
      ++defined;
      EXPECT_TRUE(jinv->allFinite());
      expect_no_nan(*a);
      EXPECT_FALSE(std::isnan(phi_q_reciprocal_condition(robot, inverse_kinematics(robot, q))));
    }
  // Far up or down, and at any angle, the bars still reach their rails: Jac is defined.
  EXPECT_GE(defined, 10);
}

// At the two singularities the figures are still numbers: a horizontal bar leaves Jac
// undefined, a direct singularity makes the condition numbers huge or infinite.
TEST(NonFiniteInput, SingularPosesGiveNoNaN) {
  const Robot robot;
  const std::optional<Pose> flat = testing::horizontal_bar_pose(robot);
  ASSERT_TRUE(flat.has_value()) << "no double lands the bar exactly horizontal";
  const IkResult flat_ik = inverse_kinematics(robot, *flat);
  EXPECT_EQ(flat_ik.radicand[3], 0.0);
  EXPECT_FALSE(inverse_jacobian(robot, flat_ik).has_value());
  EXPECT_FALSE(analyse_jacobian(robot, flat_ik).has_value());
  const double flat_rcond = phi_q_reciprocal_condition(robot, flat_ik);
  EXPECT_GT(flat_rcond, kDirectSingularityReciprocalCondition) << "Phi_q stays regular where Phi_Lambda is singular";

  const Pose singular = testing::direct_singular_pose(robot);
  const IkResult ik = inverse_kinematics(robot, singular);
  ASSERT_TRUE(ik.reachable());
  EXPECT_LT(phi_q_reciprocal_condition(robot, ik), kDirectSingularityReciprocalCondition);
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, ik);
  ASSERT_TRUE(a.has_value());
  expect_no_nan(*a);
  EXPECT_GT(a->phi_q_condition_number, 1e10);
  EXPECT_GT(a->condition_number, 1e10);
  EXPECT_LT(std::abs(a->scaled_det_phi_q), 1e-10);
}

/// What an FK result may say: never NaN; converged only with a finite pose within tolerance.
void expect_no_nan(const FkResult& r, const FkOptions& o) {
  for (std::size_t k = 0; k < r.errors.size(); ++k) {
    EXPECT_FALSE(std::isnan(r.errors[k])) << k;
    if (k + 1 < r.errors.size()) {
      EXPECT_TRUE(std::isfinite(r.errors[k])) << k;
    }
  }
  if (!r.errors.empty() && std::isinf(r.errors.back())) {
    EXPECT_EQ(r.status, FkStatus::diverged);
  }
  if (r.converged()) {
    EXPECT_TRUE(r.pose.allFinite());
    ASSERT_FALSE(r.errors.empty());
    EXPECT_LE(r.errors.back(), o.tolerance);
  }
  EXPECT_FALSE(describe(r.status).empty());
}

TEST(NonFiniteInput, FkOfNonFiniteHeightsOrStartIsNonFiniteInput) {
  const Robot robot;
  for (FkMethod method : {FkMethod::newton, FkMethod::seed})
    for (double bad : kNonFinite)
      for (int k = 0; k < 6; ++k) {
        FkOptions o;
        o.method = method;
        SliderHeights z = thesis_example_heights();
        z[k] = bad;
        const FkResult r = forward_kinematics(robot, z, o);
        EXPECT_EQ(r.status, FkStatus::non_finite_input) << k << " " << bad;
        EXPECT_TRUE(r.errors.empty());
        EXPECT_EQ(r.iterations, 0);
        expect_no_nan(r, o);

        o.initial_pose = reference_with(k, bad);
        const FkResult s = forward_kinematics(robot, thesis_example_heights(), o);
        EXPECT_EQ(s.status, FkStatus::non_finite_input) << k << " " << bad;
        EXPECT_TRUE(s.errors.empty());
      }
}

TEST(NonFiniteInput, FkOptionsThatAreNotNumbersAreInvalid) {
  const Robot robot;
  for (double tolerance : {kNaN, kInf, -kInf, -1e-300}) {
    FkOptions o;
    o.tolerance = tolerance;
    const FkResult r = forward_kinematics(robot, thesis_example_heights(), o);
    EXPECT_EQ(r.status, FkStatus::invalid_options) << tolerance;
    EXPECT_TRUE(r.errors.empty());
  }
  // A zero tolerance is valid (and can only stagnate); so is a huge iteration limit, which
  // reserves nothing absurd.
  FkOptions o;
  o.tolerance = 0.0;
  o.max_iterations = std::numeric_limits<int>::max();
  const FkResult r = forward_kinematics(robot, thesis_example_heights(), o);
  EXPECT_TRUE(r.status == FkStatus::stagnated || r.status == FkStatus::converged) << describe(r.status);
  expect_no_nan(r, o);
}

// Heights far out of range: the residual's square overflows, and that is `diverged`, with the
// infinite error as the last (and only) one; never a NaN, never converged.
TEST(NonFiniteInput, FkOfHeightsBeyondDoublesRangeDiverges) {
  const Robot robot;
  for (FkMethod method : {FkMethod::newton, FkMethod::seed}) {
    FkOptions o;
    o.method = method;
    const FkResult r = forward_kinematics(robot, SliderHeights(Vector6::Constant(1e200)), o);
    EXPECT_EQ(r.status, FkStatus::diverged);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], kInf);
    expect_no_nan(r, o);
  }
}

// Whatever finite heights and start a caller passes, the result obeys expect_no_nan.
TEST(NonFiniteInput, FkOfExtremeFiniteHeightsNeverReportsNaN) {
  const Robot robot;
  for (FkMethod method : {FkMethod::newton, FkMethod::seed})
    for (double v : kExtreme)
      for (int k = 0; k < 7; ++k) {
        SliderHeights z = thesis_example_heights();
        if (k < 6)
          z[k] = v;
        else
          z.setConstant(v);
        FkOptions o;
        o.method = method;
        o.max_iterations = 30;
        const FkResult r = forward_kinematics(robot, z, o);
        expect_no_nan(r, o);
        if (std::abs(v) > 1e6 && k < 6) {
          EXPECT_FALSE(r.converged()) << "leg " << k + 1 << " at " << v;
        }
      }
}

}  // namespace
}  // namespace hexaglide
