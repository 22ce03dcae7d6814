#pragma once
/// Fixed-size Eigen types used throughout the core (no heap allocation in them).
#include <Eigen/Core>

namespace hexaglide {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Number of legs (rail, slider, bar, platform joint) of the Hexaglide.
inline constexpr int kLegs = 6;

/// The six slider heights z_1..z_6 (mm, world z of each slider on its vertical rail): what
/// inverse kinematics gives and forward kinematics takes. A type of its own, so that it
/// cannot be passed where a Pose is meant (or the other way round); made from a bare 6-vector
/// only explicitly, `SliderHeights(v)`.
class SliderHeights : public Vector6 {
 public:
  SliderHeights() : Vector6(Vector6::Zero()) {}
  SliderHeights(double z1, double z2, double z3, double z4, double z5, double z6) { *this << z1, z2, z3, z4, z5, z6; }
  template <class Derived>
  explicit SliderHeights(const Eigen::MatrixBase<Derived>& z) : Vector6(z) {}
};

}  // namespace hexaglide
