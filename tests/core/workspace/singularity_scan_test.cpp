// The singularity scan (thesis section 7.2): a robot built singular at its reference pose is
// found so; the thesis' robot is found singular within pi/6, and the pose it returns is
// checked independently; below the first singular angle the claim holds.
#include "hexaglide/workspace/singularity_scan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/column_interval.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {
namespace {

/// A robot whose platform joints stand at the same azimuths as its rails (rails 50 mm from the
/// hexagon's vertices, joints on 353.83 mm short bars of a 400 mm platform): at the level
/// orientation every bar lies in a vertical plane through one vertical line, and the platform
/// can turn about that line with every slider held. The same robot as
/// tests/app/data/robot_singular.json.
RobotParameters planted_singular_parameters() {
  RobotParameters p;
  p.rail_offset = 50.0;
  p.platform.circumradius = 400.0;
  p.platform.short_bar_position = 60.0;
  p.platform.short_bar_length = 353.8274697700471;
  return p;
}

/// A small budget for the tests (the benchmark runs the defaults).
SingularityScanOptions quick(double max_angle) {
  SingularityScanOptions o;
  o.max_angle = max_angle;
  o.axes = 40;
  o.step = 60.0;
  o.refine = 3;
  return o;
}

/// The scaled Phi_q built here from the bar vectors, not by the program's scaled_phi_q: rows
/// [n_i^T, (n_i x (C - B_i))^T / s_2] (docs/model.md "Singularities"), with R_WP = Rx Ry Rz of
/// the pose's roll-pitch-yaw, B_i = C + R_WP B'_i, the slider above B_i on rail i at the
/// bar's length, and n_i the unit vector from the slider to B_i.
Matrix6 phi_q_from_bars(const Robot& robot, const Pose& q) {
  const Matrix3 R = (Eigen::AngleAxisd(q[3], Vector3::UnitX()) * Eigen::AngleAxisd(q[4], Vector3::UnitY()) *
                     Eigen::AngleAxisd(q[5], Vector3::UnitZ()))
                        .toRotationMatrix();
  const Vector3 C = q.head<3>();
  const double l = robot.bar_length(0);
  Matrix6 phi;
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 B = C + R * robot.joints_P()[i];
    const Vector3 foot = robot.rail_feet_W()[i];
    const double dx = B.x() - foot.x(), dy = B.y() - foot.y();
    const Vector3 slider(foot.x(), foot.y(), B.z() + std::sqrt(std::max(0.0, l * l - dx * dx - dy * dy)));
    const Vector3 n = (B - slider) / l;
    phi.block<1, 3>(i, 0) = n.transpose();
    phi.block<1, 3>(i, 3) = n.cross(C - B).transpose() / robot.joint_radius();
  }
  return phi;
}

/// The smallest singular value over the largest of the scaled Phi_q, by the SVD.
double reciprocal_condition(const Robot& robot, const Pose& q) {
  const Vector6 s = Eigen::JacobiSVD<Matrix6>(phi_q_from_bars(robot, q)).singularValues();
  return s[5] / s[0];
}

TEST(SingularityScan, ThePlantedRobotIsSingularAtItsReferencePose) {
  const Robot robot(planted_singular_parameters());
  ASSERT_TRUE(check_pose(robot, reference_pose()).inside());
  EXPECT_LT(reciprocal_condition(robot, reference_pose()), 1e-12);
  // The free motion: a turn about the vertical through C moves every joint perpendicular to
  // its bar.
  const IkResult ik = inverse_kinematics(robot, reference_pose());
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 slider(robot.rail_feet_W()[i].x(), robot.rail_feet_W()[i].y(), ik.z[i]);
    const Vector3 n = (ik.p_WB[i] - slider).normalized();
    const Vector3 v = Vector3::UnitZ().cross(ik.p_WB[i] - ik.p_WC);
    EXPECT_NEAR(n.dot(v), 0.0, 1e-9) << i;
  }
}

TEST(SingularityScan, FindsThePlantedSingularity) {
  const Robot robot(planted_singular_parameters());
  const SingularityScan s = scan_singularities(robot, quick(std::numbers::pi / 6));
  EXPECT_FALSE(s.claim_holds);
  ASSERT_TRUE(s.first_singular_angle);
  EXPECT_LT(*s.first_singular_angle, 1e-9);
  EXPECT_TRUE(is_singular_pose(robot, s.first_singular_pose));
  EXPECT_TRUE(check_pose(robot, s.first_singular_pose).inside());
  EXPECT_GT(s.worst_condition.value, 1e10);
  EXPECT_LT(s.min_abs_det.value, 1e-10);
  EXPECT_GT(s.samples, 100);
}

TEST(SingularityScan, TheThesisRobotMeetsASingularityWithinPiOverSix) {
  // The thesis' claim (section 7.2) does not hold: the scan returns a pose with a rotation of
  // about 0.333 rad at which Phi_q is singular, inside the workspace.
  const Robot robot;
  const SingularityScan s = scan_singularities(robot, quick(std::numbers::pi / 6));
  EXPECT_FALSE(s.claim_holds);
  ASSERT_TRUE(s.first_singular_angle);
  const Pose& q = s.first_singular_pose;
  EXPECT_NEAR(*s.first_singular_angle, rotation_angle(q), 1e-12);
  EXPECT_GT(*s.first_singular_angle, 0.30);
  EXPECT_LT(*s.first_singular_angle, std::numbers::pi / 6);
  // Independently: inside by the pose check, and Phi_q (built from the bars) has a nil
  // smallest singular value.
  EXPECT_TRUE(check_pose(robot, q).inside());
  EXPECT_LT(reciprocal_condition(robot, q), 1e-10);
  // The worst condition number reported is that of a singular pose of the region too.
  EXPECT_LE(rotation_angle(s.worst_condition.pose), std::numbers::pi / 6 + 1e-12);
  EXPECT_LT(reciprocal_condition(robot, s.worst_condition.pose), 1e-10);
  EXPECT_GT(s.worst_condition.value, 1e10);
  // And the same pose turned about the same axis by 0.99 of its angle is well conditioned:
  // the singularity is where the angle reaches the scan's, not a neighbourhood of bad poses.
  const Eigen::AngleAxisd turn(platform_rotation(q));
  const Pose before = pose_from(q.head<3>(), Eigen::AngleAxisd(0.99 * turn.angle(), turn.axis()).toRotationMatrix());
  EXPECT_NEAR(rotation_angle(before), 0.99 * *s.first_singular_angle, 1e-9);
  EXPECT_TRUE(check_pose(robot, before).inside());
  EXPECT_GT(reciprocal_condition(robot, before), 1e-3);
}

TEST(SingularityScan, BelowTheFirstSingularAngleTheClaimHolds) {
  const Robot robot;
  const double limit = 0.25;
  const SingularityScan s = scan_singularities(robot, quick(limit));
  EXPECT_TRUE(s.claim_holds);
  // The worst of the region, refined: inside the workspace and the region, finite.
  for (const PoseFigure* f : {&s.worst_condition, &s.min_abs_det}) {
    EXPECT_TRUE(check_pose(robot, f->pose).inside());
    EXPECT_LE(rotation_angle(f->pose), limit + 1e-9);
  }
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, s.worst_condition.pose);
  ASSERT_TRUE(a);
  EXPECT_NEAR(s.worst_condition.value, a->phi_q_condition_number, 1e-9 * a->phi_q_condition_number);
  EXPECT_GT(s.worst_condition.value, 5.0);
  EXPECT_LT(s.worst_condition.value, 1e4);
  EXPECT_NEAR(s.min_abs_det.value, std::abs(analyse_jacobian(robot, s.min_abs_det.pose)->scaled_det_phi_q), 1e-12);
  // Refining helps: the worst is at least as bad as the reference pose and the rest.
  EXPECT_GT(s.worst_condition.value, analyse_jacobian(robot, reference_pose())->phi_q_condition_number);
  // Beyond the limit it goes on to find the first singular angle.
  ASSERT_TRUE(s.first_singular_angle);
  EXPECT_GT(*s.first_singular_angle, limit);
  EXPECT_TRUE(is_singular_pose(robot, s.first_singular_pose));
  EXPECT_NEAR(s.searched_angle, std::numbers::pi / 2, 1e-12);
}

TEST(SingularityScan, WithoutRefinementTheWorstSampleIsReported) {
  // refine = 0: the figures are the worst samples' own, not the untouched defaults (a condition
  // number of 0, below its floor of 1, at the all-zero pose).
  const Robot robot;
  SingularityScanOptions o = quick(0.25);
  o.refine = 0;
  const SingularityScan s = scan_singularities(robot, o);
  EXPECT_TRUE(s.claim_holds);
  for (const PoseFigure* f : {&s.worst_condition, &s.min_abs_det}) {
    EXPECT_TRUE(check_pose(robot, f->pose).inside());
    EXPECT_LE(rotation_angle(f->pose), 0.25 + 1e-9);
  }
  // The figures at their poses, from Phi_q built here: the condition number (>= 1) and |det|.
  const Matrix6 worst = phi_q_from_bars(robot, s.worst_condition.pose);
  const Vector6 sv = Eigen::JacobiSVD<Matrix6>(worst).singularValues();
  EXPECT_GE(s.worst_condition.value, 1.0);
  EXPECT_NEAR(s.worst_condition.value, sv[0] / sv[5], 1e-9 * s.worst_condition.value);
  EXPECT_NEAR(s.min_abs_det.value, std::abs(phi_q_from_bars(robot, s.min_abs_det.pose).determinant()), 1e-12);
  // The reference pose (a column of the grid at the identity orientation) is one of the samples:
  // the worst are at least as bad as it.
  const Vector6 ref = Eigen::JacobiSVD<Matrix6>(phi_q_from_bars(robot, reference_pose())).singularValues();
  EXPECT_GE(s.worst_condition.value, ref[0] / ref[5]);
  EXPECT_LE(s.min_abs_det.value, std::abs(phi_q_from_bars(robot, reference_pose()).determinant()));
}

TEST(SingularityScan, BothSignsAtTheIdentityOrientationAreACrossingThere) {
  // The thesis robot with its short bars' roots 200 mm from the corners: at the identity
  // orientation det(Phi_q) (built here) takes both signs over the workspace's columns, so a
  // singular pose lies at that orientation and the scan must find it there, without turning
  // the platform (the samples of the level orientation are taken before the reference sign is
  // known, and are checked against it after).
  RobotParameters p;
  p.platform.short_bar_position = 200.0;
  const Robot robot(p);
  const FixedOrientation level(robot, Vector3::Zero());
  int positive = 0, negative = 0;
  for (double x = -600; x <= 600; x += 20)
    for (double y = -600; y <= 600; y += 20) {
      const ColumnInterval c = column_interval(level, x, y);
      if (!c.reachable()) continue;
      (phi_q_from_bars(robot, level.pose(x, y, c.z_high)).determinant() > 0 ? positive : negative) += 1;
    }
  ASSERT_GT(positive, 100);
  ASSERT_GT(negative, 100);

  const SingularityScan s = scan_singularities(robot, quick(std::numbers::pi / 6));
  EXPECT_FALSE(s.claim_holds);
  ASSERT_TRUE(s.first_singular_angle);
  EXPECT_EQ(*s.first_singular_angle, 0.0);
  const Pose& q = s.first_singular_pose;
  EXPECT_EQ(q.tail<3>(), Vector3::Zero());
  EXPECT_TRUE(check_pose(robot, q).inside());
  EXPECT_LT(reciprocal_condition(robot, q), 1e-10);
  // Found at the level orientation: no turned orientation was sampled (the level one, then
  // once more to bisect between its positions of opposite signs).
  EXPECT_LE(s.orientations, 2);
}

TEST(SingularityScan, RotationAngleIsTheAngleAboutTheAxis) {
  EXPECT_DOUBLE_EQ(rotation_angle(reference_pose()), 0.0);
  for (const Vector3& axis : {Vector3(1, 0, 0), Vector3(0.3, -0.5, 0.8).normalized()})
    for (double angle : {1e-7, 0.3, std::numbers::pi / 2, 3.0}) {
      const Pose q = pose_from(Vector3(0, 0, 400), Eigen::AngleAxisd(angle, axis).toRotationMatrix());
      EXPECT_NEAR(rotation_angle(q), angle, 1e-12 + 1e-9 * angle) << angle;
    }
  // Fig. 6.2's orientation (pi/6, pi/6, 0) turns by acos((cos a + cos b + cos a cos b - 1) / 2).
  const double c = std::cos(std::numbers::pi / 6);
  EXPECT_NEAR(rotation_angle(Pose(0, 0, 400, std::numbers::pi / 6, std::numbers::pi / 6, 0)),
              std::acos((2 * c + c * c - 1) / 2), 1e-12);
}

TEST(SingularityScan, BadOptionsAreRefused) {
  const Robot robot;
  for (double angle : {0.0, -0.1, 3.2, std::nan("")}) {
    SingularityScanOptions o;
    o.max_angle = angle;
    EXPECT_TRUE(find_scan_option_error(robot, o)) << angle;
    EXPECT_THROW(scan_singularities(robot, o), std::invalid_argument);
  }
  SingularityScanOptions pi;
  pi.max_angle = std::numbers::pi;
  EXPECT_FALSE(find_scan_option_error(robot, pi));
  for (double step : {0.0, -5.0, std::nan(""), 1e-4}) {
    SingularityScanOptions o;
    o.step = step;
    EXPECT_TRUE(find_scan_option_error(robot, o)) << step;
  }
}

}  // namespace
}  // namespace hexaglide
