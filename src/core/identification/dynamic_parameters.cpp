#include "hexaglide/identification/dynamic_parameters.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/model/units.hpp"
#include "model/message_text.hpp"

namespace hexaglide {
namespace {

using detail::short_text;

constexpr std::array<std::string_view, 3> kAxes = {"x", "y", "z"};
/// The inertia's entries in the robot file's order (docs/interface.md "Robot parameters").
constexpr std::array<std::string_view, 6> kInertiaEntries = {"xx", "yy", "zz", "xy", "xz", "yz"};
constexpr std::array<std::pair<int, int>, 6> kInertiaCells = {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
constexpr std::array<std::string_view, 4> kLegKeys = {"slider_mass", "bar_mass", "viscous_friction",
                                                      "coulomb_friction"};

/// The 6 entries of a symmetric tensor, in kInertiaEntries' order.
Eigen::Matrix<double, 6, 1> tensor_entries(const Matrix3& I) {
  Eigen::Matrix<double, 6, 1> e;
  for (std::size_t k = 0; k < 6; ++k) e[static_cast<int>(k)] = I(kInertiaCells[k].first, kInertiaCells[k].second);
  return e;
}

Matrix3 tensor_of(const Eigen::Matrix<double, 6, 1>& e) {
  Matrix3 I;
  for (std::size_t k = 0; k < 6; ++k) {
    const auto [r, c] = kInertiaCells[k];
    I(r, c) = I(c, r) = e[static_cast<int>(k)];
  }
  return I;
}

/// A point mass' inertia about the origin per kg: |p|^2 I - p p^T (mm^2).
Matrix3 point_inertia(const Vector3& p) { return p.squaredNorm() * Matrix3::Identity() - p * p.transpose(); }

}  // namespace

DynamicParameter dynamic_parameter(int index) {
  if (index == kPlatformMassIndex) return {DynamicGroup::platform_mass, -1, 0};
  if (index < kInertiaIndex) return {DynamicGroup::platform_first_moment, -1, index - kFirstMomentIndex};
  if (index < kLegParameterIndex) return {DynamicGroup::platform_inertia, -1, index - kInertiaIndex};
  const int k = index - kLegParameterIndex;
  return {static_cast<DynamicGroup>(static_cast<int>(DynamicGroup::slider_mass) + k % 4), k / 4, 0};
}

std::string dynamic_parameter_name(int index) {
  const DynamicParameter p = dynamic_parameter(index);
  switch (p.group) {
    case DynamicGroup::platform_mass: return "platform.mass";
    case DynamicGroup::platform_first_moment:
      return "platform.first_moment." + std::string(kAxes[static_cast<std::size_t>(p.component)]);
    case DynamicGroup::platform_inertia:
      return "platform.inertia." + std::string(kInertiaEntries[static_cast<std::size_t>(p.component)]);
    default:
      return "legs." + std::to_string(p.leg + 1) + "." +
             std::string(kLegKeys[static_cast<std::size_t>(static_cast<int>(p.group) -
                                                           static_cast<int>(DynamicGroup::slider_mass))]);
  }
}

std::string_view dynamic_parameter_unit(int index) {
  switch (dynamic_parameter(index).group) {
    case DynamicGroup::platform_first_moment: return "kg mm";
    case DynamicGroup::platform_inertia: return "kg m^2";
    case DynamicGroup::viscous_friction: return "N s/m";
    case DynamicGroup::coulomb_friction: return "N";
    default: return "kg";
  }
}

std::optional<int> dynamic_parameter_named(std::string_view name) {
  for (int j = 0; j < kDynamicParameters; ++j)
    if (dynamic_parameter_name(j) == name) return j;
  return std::nullopt;
}

std::optional<std::vector<int>> dynamic_parameters_selected_by(std::string_view entry) {
  if (const std::optional<int> j = dynamic_parameter_named(entry)) return std::vector<int>{*j};
  std::vector<int> out;
  const auto take = [&](auto&& pick) {
    for (int j = 0; j < kDynamicParameters; ++j)
      if (pick(dynamic_parameter(j), dynamic_parameter_name(j))) out.push_back(j);
  };
  const auto is_group = [](DynamicGroup g) {
    return [g](const DynamicParameter& p, const std::string&) { return p.group == g; };
  };
  if (entry == "platform") {
    take([](const DynamicParameter& p, const std::string&) { return p.leg < 0; });
  } else if (entry == "platform.first_moment") {
    take(is_group(DynamicGroup::platform_first_moment));
  } else if (entry == "platform.inertia") {
    take(is_group(DynamicGroup::platform_inertia));
  } else if (entry == "friction") {
    take([](const DynamicParameter& p, const std::string&) {
      return p.group == DynamicGroup::viscous_friction || p.group == DynamicGroup::coulomb_friction;
    });
  } else if (entry.starts_with("legs.") && entry.size() == 6 && entry[5] >= '1' && entry[5] <= '6') {
    const int leg = entry[5] - '1';
    take([leg](const DynamicParameter& p, const std::string&) { return p.leg == leg; });
  } else {
    for (std::size_t k = 0; k < kLegKeys.size(); ++k)
      if (entry == kLegKeys[k])
        take(is_group(static_cast<DynamicGroup>(static_cast<int>(DynamicGroup::slider_mass) + static_cast<int>(k))));
  }
  if (out.empty()) return std::nullopt;
  return out;
}

DynamicParameterVector dynamic_parameters(const Robot& robot) {
  const RobotParameters& p = robot.parameters();
  const double m = p.platform.mass, m_p = p.payload.mass;
  const Vector3& p_P = p.payload.position_P;
  // The payload is a point mass fixed in the platform: it adds to the mass, to m c' and to the
  // inertia about C (docs/model.md "Identification").
  const Vector3 h = m * platform_centre_of_mass_P(robot) + m_p * p_P;
  const Matrix3 I = platform_inertia_P(robot) + m_p * point_inertia(p_P);  // kg mm^2
  DynamicParameterVector theta;
  theta[kPlatformMassIndex] = m + m_p;
  theta.segment<3>(kFirstMomentIndex) = h;
  theta.segment<6>(kInertiaIndex) = tensor_entries(I) / (kMmPerM * kMmPerM);
  for (int i = 0; i < kLegs; ++i) {
    const LegParameters& d = robot.leg(i).dynamics;
    theta.segment<4>(leg_parameter_index(i, DynamicGroup::slider_mass)) << d.slider_mass, d.bar_mass,
        d.viscous_friction, d.coulomb_friction;
  }
  return theta;
}

double dynamic_parameter_scale(const Robot& robot, int index) {
  const DynamicParameterVector theta = dynamic_parameters(robot);
  const double m = theta[kPlatformMassIndex], value = std::abs(theta[index]);
  switch (dynamic_parameter(index).group) {
    case DynamicGroup::platform_mass: return m;
    case DynamicGroup::platform_first_moment: return std::max(value, m * 10.0);
    case DynamicGroup::platform_inertia:
      return std::max(value, (theta[kInertiaIndex] + theta[kInertiaIndex + 1] + theta[kInertiaIndex + 2]) / 3.0);
    case DynamicGroup::viscous_friction: return std::max(value, 1.0);
    case DynamicGroup::coulomb_friction: return std::max(value, 0.1);
    default: return std::max(value, 0.1 * m);
  }
}

std::optional<RobotParameters> with_dynamic_parameters(const RobotParameters& p, const DynamicParameterVector& theta,
                                                       std::string* why) {
  const auto fail = [why](std::string message) -> std::optional<RobotParameters> {
    if (why != nullptr) *why = std::move(message);
    return std::nullopt;
  };
  if (!theta.allFinite()) return fail("a parameter is not finite");
  RobotParameters out = p;
  const double m_p = p.payload.mass;
  const Vector3& p_P = p.payload.position_P;
  const double m = theta[kPlatformMassIndex] - m_p;
  if (!(m > 0.0))
    return fail("platform.mass is " + short_text(theta[kPlatformMassIndex]) + " kg" +
                (m_p > 0.0 ? ", not above the payload's " + short_text(m_p) + " kg" : std::string()));
  out.platform.mass = m;
  out.platform.centre_of_mass = Vector3((theta.segment<3>(kFirstMomentIndex) - m_p * p_P) / m);
  const Matrix3 I = tensor_of(theta.segment<6>(kInertiaIndex)) - m_p * point_inertia(p_P) / (kMmPerM * kMmPerM);
  const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(I, Eigen::EigenvaluesOnly);
  if (!(eigen.eigenvalues()[0] > 0.0))
    return fail("platform.inertia is not positive definite (its smallest principal moment is " +
                short_text(eigen.eigenvalues()[0]) + " kg m^2)");
  out.platform.inertia = I;
  for (int i = 0; i < kLegs; ++i) {
    LegOverrides& leg = out.leg_overrides[static_cast<std::size_t>(i)];
    const int j = leg_parameter_index(i, DynamicGroup::slider_mass);
    for (int k = 0; k < 4; ++k)
      if (theta[j + k] < 0.0)
        return fail(dynamic_parameter_name(j + k) + " is " + short_text(theta[j + k]) + " " +
                    std::string(dynamic_parameter_unit(j + k)) + ": it must be at least 0");
    leg.slider_mass = theta[j];
    leg.bar_mass = theta[j + 1];
    leg.viscous_friction = theta[j + 2];
    leg.coulomb_friction = theta[j + 3];
  }
  if (const std::optional<ParameterError> error = find_parameter_error(out))
    return fail(error->key + " " + error->message);
  return out;
}

}  // namespace hexaglide
