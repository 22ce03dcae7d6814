#pragma once
/// The inertial and friction parameters theta that the dynamics are linear in (docs/model.md
/// "Identification: masses and friction from a logged motion"): the platform's mass, first
/// moment and inertia about C (the payload merged into them), then each leg's slider mass, bar
/// mass, viscous and Coulomb friction.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// 10 of the platform, 4 per leg.
inline constexpr int kDynamicParameters = 34;
using DynamicParameterVector = Eigen::Matrix<double, kDynamicParameters, 1>;

enum class DynamicGroup {
  platform_mass,          ///< m (kg), platform and payload
  platform_first_moment,  ///< m c' (kg mm, platform frame; x, y, z)
  platform_inertia,       ///< about C (kg m^2, platform frame; xx, yy, zz, xy, xz, yz, tensor entries)
  slider_mass,            ///< m_s,i (kg)
  bar_mass,               ///< m_b,i (kg)
  viscous_friction,       ///< c_v,i (N s/m)
  coulomb_friction,       ///< F_c,i (N)
};

/// Index of each block of theta: platform_mass 0, first moment 1..3, inertia 4..9, then leg i's
/// slider mass, bar mass, viscous, Coulomb at 10 + 4 i + 0..3.
inline constexpr int kPlatformMassIndex = 0;
inline constexpr int kFirstMomentIndex = 1;
inline constexpr int kInertiaIndex = 4;
inline constexpr int kLegParameterIndex = 10;
constexpr int leg_parameter_index(int leg, DynamicGroup group) {
  return kLegParameterIndex + 4 * leg + (static_cast<int>(group) - static_cast<int>(DynamicGroup::slider_mass));
}

/// One entry of theta.
struct DynamicParameter {
  DynamicGroup group = DynamicGroup::platform_mass;
  int leg = -1;       ///< 0..5 for a leg's, -1 for the platform's
  int component = 0;  ///< the axis of a first moment (0..2) or inertia entry (0..5)
};

/// The entry at `index` (0 <= index < kDynamicParameters).
DynamicParameter dynamic_parameter(int index);

/// Its name: "platform.mass", "platform.first_moment.x", "platform.inertia.xy",
/// "legs.3.slider_mass", "legs.3.bar_mass", "legs.3.viscous_friction", "legs.3.coulomb_friction".
std::string dynamic_parameter_name(int index);

/// Its unit: "kg", "kg mm", "kg m^2", "N s/m", "N".
std::string_view dynamic_parameter_unit(int index);

/// The index of a name as dynamic_parameter_name writes it, or nothing.
std::optional<int> dynamic_parameter_named(std::string_view name);

/// The indices a list entry selects, or nothing for an entry that is neither a name nor a
/// group: a name, or a group "platform" (the 10), "platform.mass", "platform.first_moment",
/// "platform.inertia", "slider_mass", "bar_mass", "viscous_friction", "coulomb_friction",
/// "friction" (both), "legs.3" (the leg's 4).
std::optional<std::vector<int>> dynamic_parameters_selected_by(std::string_view entry);

/// The size of parameter `index` that matters on `robot`, against which its standard deviation
/// is judged (docs/model.md "Identification"): its value on the robot, but at least a tenth of
/// the platform's (and payload's) mass for a slider's or bar's mass, that mass times 10 mm for
/// a first moment, a third of the trace of the inertia about C for an inertia entry,
/// 1 N s/m for viscous and 0.1 N for Coulomb friction.
double dynamic_parameter_scale(const Robot& robot, int index);

/// theta of `robot`: the platform's mass, m c' and inertia about C (platform_inertia_P's, with
/// a payload's point mass added to all three), each leg's own masses and friction.
DynamicParameterVector dynamic_parameters(const Robot& robot);

/// `p` with the dynamics of theta: each leg's masses and friction written into
/// p.leg_overrides, the platform's mass, centre of mass (m c' / m) and inertia (explicit) set
/// so that with p's payload kept the platform and payload together have theta's. Nothing
/// (with `why` naming the parameter) where theta makes no robot: a mass that is negative, a
/// platform mass not above the payload's, an inertia that is not positive definite.
std::optional<RobotParameters> with_dynamic_parameters(const RobotParameters& p, const DynamicParameterVector& theta,
                                                       std::string* why = nullptr);

}  // namespace hexaglide
