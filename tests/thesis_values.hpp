#pragma once
// The thesis' and docs/model.md's figures, stated once for every test (core, app, end-to-end,
// render, benchmarks): the Fig. 5.2 pose and its Jac, the independent check values of
// docs/model.md "Singularities", and its tables of rail feet and platform joints. The thesis'
// forward-kinematics example heights are the core's own thesis_example_heights().
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::thesis {

/// The pose of the thesis' Fig. 5.2 (docs/model.md "Check values"): (200, 100, 400, pi/6, 0, 0).
inline Pose fig_5_2_pose() { return Pose(200, 100, 400, std::numbers::pi / 6, 0, 0); }

/// The same pose as a user types it on the command line (`--pose`).
inline constexpr const char* kFig5_2PoseText = "200,100,400,pi/6,0,0";

/// Jac at the Fig. 5.2 pose, as the thesis prints it (4 decimals).
inline constexpr double kFig5_2Jac[6][6] = {{-0.1107, 0.9838, -1.0000, 90.5164, 248.3758, 234.3241},
                                            {-0.0911, -0.5784, -1.0000, -38.4510, 241.6493, -136.2622},
                                            {-0.1983, -0.5418, -1.0000, -145.9492, -88.9346, 77.1289},
                                            {1.6683, 0.2547, -1.0000, -177.3944, -31.1172, -303.8644},
                                            {1.6312, 0.1345, -1.0000, 166.6647, -325.7180, 228.0381},
                                            {-0.2377, 0.9258, -1.0000, 325.9025, -35.4751, -110.2951}};

/// docs/model.md "Singularities", from an independent implementation, to the digits printed there:
/// at the Fig. 5.2 pose the raw det(Phi_q) (mm^3), the det with the rotational columns divided
/// by s_2, and the condition number of Jac scaled the same way; that condition number at the
/// reference pose.
inline constexpr double kFig5_2DetPhiQ = -3.596089e7;
inline constexpr double kFig5_2ScaledDetPhiQ = -2.204756;
inline constexpr double kFig5_2Condition = 4.509585;
inline constexpr double kReferenceCondition = 2.596024;

/// docs/model.md "Base and rails": the rail feet G_i (x, y), mm, 4 decimals.
inline constexpr double kRailFeet[6][2] = {{523.3392, -656.8500}, {523.3392, 656.8500},   {307.1792, 781.6500},
                                           {-830.5184, 124.8000}, {-830.5184, -124.8000}, {307.1792, -781.6500}};

/// docs/model.md "Platform": the joints B'_i (x, y in mm, phi_i in degrees), 4 decimals.
inline constexpr double kJoints[6][3] = {{244.6871, -66.6589, -15.2390},   {244.6871, 66.6589, 15.2390},
                                         {-64.6153, 245.2346, 104.7610},   {-180.0718, 178.5758, 135.2390},
                                         {-180.0718, -178.5758, 224.7610}, {-64.6153, -245.2346, 255.2390}};

/// docs/model.md "Platform": the joint radius s_2, the short-bar root radius s_1, the side b and
/// the circumradius h_1 (mm); "Inverse kinematics": every slider height at the reference pose.
inline constexpr double kJointRadius = 253.6043;
inline constexpr double kShortBarRootRadius = 225.5263;
inline constexpr double kPlatformSide = 477.1515;
inline constexpr double kCircumradius = 275.483575;
inline constexpr double kReferenceHeight = 1157.6460;

/// Values as typed on the command line, separated by `separator` (each the shortest text
/// that reads back exactly): "1410,1540.9,1510.3,1019.1,931,1297.9".
inline std::string typed(const Vector6& v, char separator = ',') {
  std::string s;
  for (int i = 0; i < 6; ++i) {
    char text[32];
    const auto r = std::to_chars(text, text + sizeof text, v[i]);
    if (i > 0) s += separator;
    s.append(text, r.ptr);
  }
  return s;
}

/// The thesis' example heights (Fig. 4.2) as a MATLAB vector, "[1410 1540.9 1510.3 1019.1 931 1297.9]".
inline std::string example_heights_text() {
  // Appended piece by piece: `"[" + std::string` trips GCC 12's false -Wrestrict (PR 105329).
  std::string s(1, '[');
  s += typed(thesis_example_heights(), ' ');
  s += ']';
  return s;
}

}  // namespace hexaglide::thesis
