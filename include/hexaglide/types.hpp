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

}  // namespace hexaglide
